<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="29" fitness="36.33642033625686" valid="true" heading_deg="2.3815039774060467"/>
  <GenH>
    <Pi/>
  </GenH>
  <GenV>
    <cos>
      <add>
        <add>
          <Pi/>
          <sub>
            <segment_ID/>
            <Pi/>
          </sub>
        </add>
        <mul>
          <const value="0.23143859915792042"/>
          <time/>
        </mul>
      </add>
    </cos>
  </GenV>
</genome>
