<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="11" fitness="17.280202573152813" valid="true" heading_deg="39.23708631091168"/>
  <GenH>
    <cos>
      <const value="0.976850732900203"/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
