<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="6" fitness="15.255211651749079" valid="true" heading_deg="12.39972490425656"/>
  <GenH>
    <add>
      <segment_ID/>
      <segment_ID/>
    </add>
  </GenH>
  <GenV>
    <cos>
      <add>
        <sub>
          <segment_ID/>
          <ADF/>
        </sub>
        <mul>
          <const value="0.23143859915792042"/>
          <time/>
        </mul>
      </add>
    </cos>
  </GenV>
</genome>
