<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="14" fitness="70.15494029540595" valid="true" heading_deg="10.429004804218762"/>
  <GenH>
    <cos>
      <sub>
        <segment_ID/>
        <time/>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <mul>
      <const value="0.40868912916159017"/>
      <ADF/>
    </mul>
  </GenV>
</genome>
