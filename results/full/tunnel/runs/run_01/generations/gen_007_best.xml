<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="7" fitness="13.569175890289964" valid="true" heading_deg="25.51343769405963"/>
  <GenH>
    <cos>
      <mul>
        <div>
          <Pi/>
          <segment_ID/>
        </div>
        <add>
          <time/>
          <segment_ID/>
        </add>
      </mul>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <cos>
        <const value="1.634841904256895"/>
      </cos>
    </sin>
  </GenV>
</genome>
