<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="12" fitness="38.22464473612677" valid="true" heading_deg="88.66282343580352"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
