<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="4" fitness="44.38289793195441" valid="true" heading_deg="55.59702010584224"/>
  <GenH>
    <cos>
      <add>
        <segment_ID/>
        <time/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
