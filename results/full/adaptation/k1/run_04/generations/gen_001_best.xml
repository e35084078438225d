<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="1" fitness="9.098298952351627" valid="true" heading_deg="38.01451541025881"/>
  <GenH>
    <cos>
      <add>
        <time/>
        <time/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <add>
      <sin>
        <segment_ID/>
      </sin>
      <sin>
        <ADF/>
      </sin>
    </add>
  </GenV>
</genome>
