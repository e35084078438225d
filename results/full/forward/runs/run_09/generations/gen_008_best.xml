<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="8" fitness="17.10316152908695" valid="true" heading_deg="3.2549254333199706"/>
  <GenH>
    <add>
      <cos>
        <time/>
      </cos>
      <add>
        <const value="0.5745727478607241"/>
        <segment_ID/>
      </add>
    </add>
  </GenH>
  <GenV>
    <add>
      <time/>
      <Pi/>
    </add>
  </GenV>
</genome>
