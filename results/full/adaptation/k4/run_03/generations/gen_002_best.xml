<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="2" fitness="13.537475888435887" valid="true" heading_deg="60.12013180543288"/>
  <GenH>
    <cos>
      <sub>
        <sin>
          <time/>
        </sin>
        <time/>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <mul>
      <ADF/>
      <segment_ID/>
    </mul>
  </GenV>
</genome>
