<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="1" fitness="5.93378327597051" valid="true" heading_deg="41.55502429241316"/>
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
      <div>
        <ADF/>
        <time/>
      </div>
    </add>
  </GenV>
</genome>
