<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="25" fitness="32.72653810492635" valid="true" heading_deg="18.237127126359688"/>
  <GenH>
    <sin>
      <div>
        <Pi/>
        <Pi/>
      </div>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <add>
        <sub>
          <segment_ID/>
          <ADF/>
        </sub>
        <mul>
          <const value="0.23143859915792042"/>
          <time/>
        </mul>
      </add>
    </cos>
  </GenV>
</genome>
