<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="8" fitness="47.26822850294636" valid="true" heading_deg="80.79563044152917"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <add>
        <sin>
          <add>
            <time/>
            <time/>
          </add>
        </sin>
        <time/>
      </add>
    </sin>
  </GenV>
</genome>
