<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="0" fitness="8.618569815629192" valid="true" heading_deg="38.11529185819909"/>
  <GenH>
    <sub>
      <sin>
        <sub>
          <const value="0.2786445644002882"/>
          <time/>
        </sub>
      </sin>
      <mul>
        <sub>
          <Pi/>
          <Pi/>
        </sub>
        <add>
          <segment_ID/>
          <const value="1.4088407052204783"/>
        </add>
      </mul>
    </sub>
  </GenH>
  <GenV>
    <add>
      <sub>
        <cos>
          <Pi/>
        </cos>
        <mul>
          <segment_ID/>
          <time/>
        </mul>
      </sub>
      <sin>
        <div>
          <segment_ID/>
          <segment_ID/>
        </div>
      </sin>
    </add>
  </GenV>
</genome>
