<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="1" fitness="35.87262772608931" valid="true" heading_deg="79.98608123249201"/>
  <GenH>
    <sin>
      <add>
        <time/>
        <segment_ID/>
      </add>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <div>
        <const value="1.2113940184437495"/>
        <ADF/>
      </div>
      <div>
        <time/>
        <Pi/>
      </div>
    </mul>
  </GenV>
</genome>
