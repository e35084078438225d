<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="5" fitness="38.00869010198131" valid="true" heading_deg="84.5407267139789"/>
  <GenH>
    <cos>
      <add>
        <Pi/>
        <time/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <time/>
      </sin>
    </sin>
  </GenV>
</genome>
