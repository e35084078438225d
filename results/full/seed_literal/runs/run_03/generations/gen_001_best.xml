<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="1" fitness="21.46050885952312" valid="true" heading_deg="1.2034603995910322"/>
  <GenH>
    <cos>
      <sub>
        <time/>
        <segment_ID/>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <add>
      <cos>
        <Pi/>
      </cos>
      <mul>
        <Pi/>
        <const value="0.31318798620546495"/>
      </mul>
    </add>
  </GenV>
</genome>
