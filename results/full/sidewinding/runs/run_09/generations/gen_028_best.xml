<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="28" fitness="77.85849349309544" valid="true" heading_deg="88.66048526003237"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <Pi/>
        <sin>
          <add>
            <Pi/>
            <time/>
          </add>
        </sin>
      </mul>
    </sin>
  </GenV>
</genome>
