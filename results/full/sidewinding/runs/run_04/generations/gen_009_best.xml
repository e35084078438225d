<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="9" fitness="20.510761607162035" valid="true" heading_deg="88.75903353959954"/>
  <GenH>
    <sub>
      <mul>
        <mul>
          <const value="0.10527315118123037"/>
          <const value="1.9163940794186094"/>
        </mul>
        <add>
          <Pi/>
          <const value="1.8949635803532703"/>
        </add>
      </mul>
      <mul>
        <add>
          <time/>
          <segment_ID/>
        </add>
        <cos>
          <time/>
        </cos>
      </mul>
    </sub>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
