<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="6" fitness="20.430585987768495" valid="true" heading_deg="64.94788146087798"/>
  <GenH>
    <mul>
      <segment_ID/>
      <segment_ID/>
    </mul>
  </GenH>
  <GenV>
    <sub>
      <mul>
        <mul>
          <add>
            <div>
              <const value="1.6134875322764712"/>
              <Pi/>
            </div>
            <sin>
              <time/>
            </sin>
          </add>
          <cos>
            <mul>
              <const value="0.49905395215575155"/>
              <segment_ID/>
            </mul>
          </cos>
        </mul>
        <add>
          <cos>
            <add>
              <time/>
              <Pi/>
            </add>
          </cos>
          <div>
            <add>
              <Pi/>
              <const value="1.7373930522376704"/>
            </add>
            <div>
              <const value="0.33435934287308866"/>
              <segment_ID/>
            </div>
          </div>
        </add>
      </mul>
      <sub>
        <mul>
          <cos>
            <add>
              <Pi/>
              <segment_ID/>
            </add>
          </cos>
          <mul>
            <div>
              <Pi/>
              <const value="0.4032780923459369"/>
            </div>
            <sin>
              <ADF/>
            </sin>
          </mul>
        </mul>
        <sin>
          <cos>
            <sin>
              <ADF/>
            </sin>
          </cos>
        </sin>
      </sub>
    </sub>
  </GenV>
</genome>
