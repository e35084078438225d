<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="6" fitness="22.056966691896474" valid="true" heading_deg="4.102151199188989"/>
  <GenH>
    <cos>
      <div>
        <cos>
          <sub>
            <time/>
            <time/>
          </sub>
        </cos>
        <sin>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
        </sin>
      </div>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <add>
        <const value="1.2676372138903647"/>
        <Pi/>
      </add>
    </cos>
  </GenV>
</genome>
