<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="11" fitness="23.05992850105203" valid="true" heading_deg="38.12714700144065"/>
  <GenH>
    <div>
      <sin>
        <add>
          <segment_ID/>
          <time/>
        </add>
      </sin>
      <segment_ID/>
    </div>
  </GenH>
  <GenV>
    <add>
      <sin>
        <time/>
      </sin>
      <sin>
        <mul>
          <segment_ID/>
          <segment_ID/>
        </mul>
      </sin>
    </add>
  </GenV>
</genome>
