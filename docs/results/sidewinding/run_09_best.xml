<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="8" fitness="43.76299539134908" valid="true" heading_deg="88.1746884370289"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <add>
        <Pi/>
        <time/>
      </add>
    </sin>
  </GenV>
</genome>
