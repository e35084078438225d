<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="3" fitness="7.6090855473379415" valid="true" heading_deg="51.05696335647205"/>
  <GenH>
    <add>
      <cos>
        <time/>
      </cos>
      <time/>
    </add>
  </GenH>
  <GenV>
    <sin>
      <ADF/>
    </sin>
  </GenV>
</genome>
