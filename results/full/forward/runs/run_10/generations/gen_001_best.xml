<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="1" fitness="8.396535583008768" valid="true" heading_deg="20.932122618630586"/>
  <GenH>
    <add>
      <mul>
        <time/>
        <cos>
          <Pi/>
        </cos>
      </mul>
      <div>
        <const value="1.4455060553008774"/>
        <add>
          <segment_ID/>
          <const value="0.2840737531193016"/>
        </add>
      </div>
    </add>
  </GenH>
  <GenV>
    <sub>
      <cos>
        <ADF/>
      </cos>
      <cos>
        <segment_ID/>
      </cos>
    </sub>
  </GenV>
</genome>
