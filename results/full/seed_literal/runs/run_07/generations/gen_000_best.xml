<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="0" fitness="19.35820493939842" valid="true" heading_deg="16.006118716652942"/>
  <GenH>
    <cos>
      <Pi/>
    </cos>
  </GenH>
  <GenV>
    <add>
      <cos>
        <ADF/>
      </cos>
      <sin>
        <sub>
          <ADF/>
          <ADF/>
        </sub>
      </sin>
    </add>
  </GenV>
</genome>
