<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="23" fitness="56.67175164739147" valid="true" heading_deg="87.91333103301787"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <add>
        <cos>
          <const value="1.9352986566822932"/>
        </cos>
        <time/>
      </add>
    </sin>
  </GenV>
</genome>
