<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="10" fitness="68.517785712139" valid="true" heading_deg="89.88501931167801"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <sin>
          <time/>
        </sin>
        <Pi/>
      </mul>
    </sin>
  </GenV>
</genome>
