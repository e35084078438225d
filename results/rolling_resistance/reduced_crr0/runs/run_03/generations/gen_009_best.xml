<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="9" fitness="25.724850744008645" valid="true" heading_deg="87.02170042486094"/>
  <GenH>
    <cos>
      <add>
        <time/>
        <const value="0.14089960934103996"/>
      </add>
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
