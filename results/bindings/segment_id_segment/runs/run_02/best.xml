<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="6" fitness="15.060483674491545" valid="true" heading_deg="69.18631001336831"/>
  <GenH>
    <sub>
      <sin>
        <time/>
      </sin>
      <cos>
        <Pi/>
      </cos>
    </sub>
  </GenH>
  <GenV>
    <sin>
      <add>
        <segment_ID/>
        <ADF/>
      </add>
    </sin>
  </GenV>
</genome>
