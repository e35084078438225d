<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="24" fitness="68.517785712139" valid="true" heading_deg="89.88501931167801"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <Pi/>
        <sin>
          <time/>
        </sin>
      </mul>
    </sin>
  </GenV>
</genome>
