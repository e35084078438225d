<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="10.046680984953927" valid="true" heading_deg="84.09908642717869"/>
  <GenH>
    <div>
      <time/>
      <const value="0.23195245851519064"/>
    </div>
  </GenH>
  <GenV>
    <cos>
      <ADF/>
    </cos>
  </GenV>
</genome>
