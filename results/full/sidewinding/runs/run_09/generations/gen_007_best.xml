<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="7" fitness="38.74319605554059" valid="true" heading_deg="84.54243494227254"/>
  <GenH>
    <sin>
      <sub>
        <add>
          <Pi/>
          <time/>
        </add>
        <add>
          <const value="1.8998715417201053"/>
          <const value="1.826868712650397"/>
        </add>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <add>
        <Pi/>
        <time/>
      </add>
    </sin>
  </GenV>
</genome>
