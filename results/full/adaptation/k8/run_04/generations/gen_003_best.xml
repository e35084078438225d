<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="3" fitness="16.90481044661248" valid="true" heading_deg="11.843493758817601"/>
  <GenH>
    <sin>
      <Pi/>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <segment_ID/>
        <time/>
      </sub>
    </cos>
  </GenV>
</genome>
