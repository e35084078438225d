<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="21" fitness="30.922567849239268" valid="true" heading_deg="5.787899931654061"/>
  <GenH>
    <add>
      <Pi/>
      <Pi/>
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
