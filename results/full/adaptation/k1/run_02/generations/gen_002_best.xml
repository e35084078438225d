<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="2" fitness="12.773984676063982" valid="true" heading_deg="86.71877918501896"/>
  <GenH>
    <sub>
      <sub>
        <segment_ID/>
        <Pi/>
      </sub>
      <mul>
        <segment_ID/>
        <time/>
      </mul>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <Pi/>
      </sin>
      <sub>
        <segment_ID/>
        <ADF/>
      </sub>
    </mul>
  </GenV>
</genome>
