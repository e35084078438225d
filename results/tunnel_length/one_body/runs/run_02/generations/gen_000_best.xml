<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="6.340353784459793" valid="true" heading_deg="0.43748261217273277"/>
  <GenH>
    <add>
      <mul>
        <const value="0.4532860384389086"/>
        <time/>
      </mul>
      <cos>
        <segment_ID/>
      </cos>
    </add>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <ADF/>
        <segment_ID/>
      </sub>
    </cos>
  </GenV>
</genome>
