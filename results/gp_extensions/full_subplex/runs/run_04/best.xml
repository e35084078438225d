<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="1" fitness="14.927075307903586" valid="true" heading_deg="62.29960585510016"/>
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
          <segment_ID/>
          <time/>
        </add>
        <cos>
          <time/>
        </cos>
      </mul>
    </sub>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <add>
          <Pi/>
          <ADF/>
        </add>
        <sub>
          <ADF/>
          <const value="0.0043247380495805565"/>
        </sub>
      </sub>
    </cos>
  </GenV>
</genome>
