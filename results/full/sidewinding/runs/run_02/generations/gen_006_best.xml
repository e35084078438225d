<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="6" fitness="39.13773422951522" valid="true" heading_deg="86.19259205981629"/>
  <GenH>
    <sin>
      <cos>
        <time/>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
