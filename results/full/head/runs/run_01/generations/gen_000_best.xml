<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="0" fitness="26.489622694694482" valid="true" heading_deg="66.95980609963378"/>
  <GenH>
    <div>
      <div>
        <Pi/>
        <segment_ID/>
      </div>
      <cos>
        <segment_ID/>
      </cos>
    </div>
  </GenH>
  <GenV>
    <add>
      <sin>
        <ADF/>
      </sin>
      <cos>
        <ADF/>
      </cos>
    </add>
  </GenV>
</genome>
