<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="2" fitness="11.119271884656733" valid="true" heading_deg="11.811428158581734"/>
  <GenH>
    <sub>
      <div>
        <Pi/>
        <Pi/>
      </div>
      <div>
        <segment_ID/>
        <const value="0.6264401937476041"/>
      </div>
    </sub>
  </GenH>
  <GenV>
    <cos>
      <add>
        <Pi/>
        <time/>
      </add>
    </cos>
  </GenV>
</genome>
