<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="10" fitness="14.196925090432012" valid="true" heading_deg="85.10079349535945"/>
  <GenH>
    <sin>
      <div>
        <segment_ID/>
        <time/>
      </div>
    </sin>
  </GenH>
  <GenV>
    <sub>
      <time/>
      <time/>
    </sub>
  </GenV>
</genome>
