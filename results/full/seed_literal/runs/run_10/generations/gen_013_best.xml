<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="13" fitness="72.93839418403358" valid="true" heading_deg="0.46268781247830765"/>
  <GenH>
    <sin>
      <add>
        <sub>
          <time/>
          <cos>
            <segment_ID/>
          </cos>
        </sub>
        <segment_ID/>
      </add>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <cos>
        <cos>
          <sub>
            <sub>
              <const value="1.6429163055743852"/>
              <time/>
            </sub>
            <cos>
              <sub>
                <sub>
                  <const value="1.6429163055743852"/>
                  <time/>
                </sub>
                <add>
                  <segment_ID/>
                  <segment_ID/>
                </add>
              </sub>
            </cos>
          </sub>
        </cos>
      </cos>
      <add>
        <ADF/>
        <mul>
          <const value="0.020603031725776155"/>
          <ADF/>
        </mul>
      </add>
    </mul>
  </GenV>
</genome>
