<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="8" fitness="32.44627137782152" valid="true" heading_deg="80.62841624485867"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <const value="0.9343857835976255"/>
        <time/>
      </sub>
    </cos>
  </GenV>
</genome>
