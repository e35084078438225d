<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="0" fitness="3.7584792001666685" valid="true" heading_deg="82.31211943993247"/>
  <GenH>
    <div>
      <segment_ID/>
      <sin>
        <time/>
      </sin>
    </div>
  </GenH>
  <GenV>
    <add>
      <add>
        <Pi/>
        <ADF/>
      </add>
      <mul>
        <Pi/>
        <time/>
      </mul>
    </add>
  </GenV>
</genome>
