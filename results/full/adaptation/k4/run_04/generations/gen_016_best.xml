<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="16" fitness="17.237889135624368" valid="true" heading_deg="41.29836396240334"/>
  <GenH>
    <sin>
      <div>
        <div>
          <sin>
            <add>
              <segment_ID/>
              <time/>
            </add>
          </sin>
          <mul>
            <div>
              <segment_ID/>
              <const value="1.308286996228072"/>
            </div>
            <sub>
              <add>
                <const value="1.8605898662794702"/>
                <segment_ID/>
              </add>
              <segment_ID/>
            </sub>
          </mul>
        </div>
        <sin>
          <cos>
            <sin>
              <time/>
            </sin>
          </cos>
        </sin>
      </div>
    </sin>
  </GenH>
  <GenV>
    <add>
      <add>
        <ADF/>
        <time/>
      </add>
      <mul>
        <cos>
          <sin>
            <mul>
              <const value="0.8071299810163135"/>
              <segment_ID/>
            </mul>
          </sin>
        </cos>
        <add>
          <sub>
            <sub>
              <segment_ID/>
              <Pi/>
            </sub>
            <sub>
              <segment_ID/>
              <const value="1.7832525685160183"/>
            </sub>
          </sub>
          <mul>
            <Pi/>
            <sub>
              <const value="0.5344077934966687"/>
              <ADF/>
            </sub>
          </mul>
        </add>
      </mul>
    </add>
  </GenV>
</genome>
