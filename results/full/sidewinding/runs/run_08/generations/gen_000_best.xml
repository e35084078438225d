<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="0" fitness="27.648662381276868" valid="true" heading_deg="89.00401973572629"/>
  <GenH>
    <sin>
      <time/>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <time/>
    </cos>
  </GenV>
</genome>
