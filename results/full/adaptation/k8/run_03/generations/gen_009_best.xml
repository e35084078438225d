<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="9" fitness="18.06724644221058" valid="true" heading_deg="3.772272545920453"/>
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
      <add>
        <const value="0.13761000183822492"/>
        <ADF/>
      </add>
      <mul>
        <Pi/>
        <const value="0.31318798620546495"/>
      </mul>
    </add>
  </GenV>
</genome>
