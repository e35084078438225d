<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="14" fitness="87.66803401790027" valid="true" heading_deg="5.7383653510845365"/>
  <GenH>
    <sin>
      <mul>
        <const value="0.41105371393688706"/>
        <add>
          <add>
            <segment_ID/>
            <Pi/>
          </add>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
        </add>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <Pi/>
      </sin>
      <mul>
        <segment_ID/>
        <time/>
      </mul>
    </mul>
  </GenV>
</genome>
