<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="0" fitness="11.570992325726934" valid="true" heading_deg="72.23814942155909"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <mul>
          <add>
            <time/>
            <time/>
          </add>
          <cos>
            <Pi/>
          </cos>
        </mul>
      </sin>
    </sin>
  </GenV>
</genome>
