<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="8" fitness="91.77078183723684" valid="true" heading_deg="82.1529369392753"/>
  <GenH>
    <sin>
      <add>
        <mul>
          <Pi/>
          <const value="1.0215411532192757"/>
        </mul>
        <time/>
      </add>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <time/>
    </cos>
  </GenV>
</genome>
