<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="11" fitness="22.765365436533113" valid="true" heading_deg="47.62061638526921"/>
  <GenH>
    <div>
      <cos>
        <add>
          <time/>
          <segment_ID/>
        </add>
      </cos>
      <mul>
        <segment_ID/>
        <const value="0.7359573360505591"/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <ADF/>
  </GenV>
</genome>
