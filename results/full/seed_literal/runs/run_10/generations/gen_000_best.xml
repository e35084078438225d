<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="0" fitness="19.35820493939842" valid="true" heading_deg="16.006118716652942"/>
  <GenH>
    <cos>
      <Pi/>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <cos>
        <Pi/>
      </cos>
    </cos>
  </GenV>
</genome>
