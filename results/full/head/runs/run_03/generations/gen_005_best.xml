<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="5" fitness="17.780608314703255" valid="true" heading_deg="32.45067137845615"/>
  <GenH>
    <sub>
      <sin>
        <cos>
          <Pi/>
        </cos>
      </sin>
      <sub>
        <cos>
          <segment_ID/>
        </cos>
        <mul>
          <segment_ID/>
          <const value="0.21840307566820427"/>
        </mul>
      </sub>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <add>
        <add>
          <ADF/>
          <ADF/>
        </add>
        <mul>
          <time/>
          <const value="1.841986635626239"/>
        </mul>
      </add>
      <sub>
        <cos>
          <segment_ID/>
        </cos>
        <mul>
          <ADF/>
          <ADF/>
        </mul>
      </sub>
    </mul>
  </GenV>
</genome>
