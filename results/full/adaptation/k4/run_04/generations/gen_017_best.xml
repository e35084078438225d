<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="17" fitness="17.36051417012025" valid="true" heading_deg="35.94509801229637"/>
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
        <sin>
          <const value="1.721226962424434"/>
        </sin>
      </mul>
    </add>
  </GenV>
</genome>
