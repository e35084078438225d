<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="0" fitness="6.144167659915012" valid="true" heading_deg="9.050509322369512"/>
  <GenH>
    <cos>
      <add>
        <sin>
          <time/>
        </sin>
        <segment_ID/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <sin>
        <sub>
          <ADF/>
          <Pi/>
        </sub>
      </sin>
    </cos>
  </GenV>
</genome>
