<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="10" fitness="19.74485620865185" valid="true" heading_deg="89.75448109937923"/>
  <GenH>
    <div>
      <cos>
        <time/>
      </cos>
      <add>
        <Pi/>
        <segment_ID/>
      </add>
    </div>
  </GenH>
  <GenV>
    <div>
      <ADF/>
      <Pi/>
    </div>
  </GenV>
</genome>
