<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="3" fitness="58.00825503887324" valid="true" heading_deg="86.85150789908782"/>
  <GenH>
    <sub>
      <Pi/>
      <time/>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <mul>
        <sin>
          <Pi/>
        </sin>
        <sub>
          <time/>
          <time/>
        </sub>
      </mul>
      <cos>
        <cos>
          <Pi/>
        </cos>
      </cos>
    </mul>
  </GenV>
</genome>
