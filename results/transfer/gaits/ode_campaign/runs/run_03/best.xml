<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="7" fitness="56.49143766682074" valid="true" heading_deg="89.31856982195438"/>
  <GenH>
    <cos>
      <add>
        <const value="1.049432142245976"/>
        <time/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <add>
      <cos>
        <time/>
      </cos>
      <sin>
        <ADF/>
      </sin>
    </add>
  </GenV>
</genome>
