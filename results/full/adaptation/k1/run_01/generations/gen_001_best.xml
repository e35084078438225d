<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="1" fitness="12.879411059262473" valid="true" heading_deg="81.7283204035481"/>
  <GenH>
    <cos>
      <add>
        <Pi/>
        <sub>
          <Pi/>
          <time/>
        </sub>
      </add>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <cos>
        <time/>
      </cos>
    </cos>
  </GenV>
</genome>
