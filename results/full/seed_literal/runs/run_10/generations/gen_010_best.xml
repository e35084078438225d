<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="10" fitness="65.81025259240026" valid="true" heading_deg="29.36576571354863"/>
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
            <add>
              <segment_ID/>
              <segment_ID/>
            </add>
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
