<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="3" fitness="41.15752545395437" valid="true" heading_deg="68.71090518088631"/>
  <GenH>
    <add>
      <cos>
        <time/>
      </cos>
      <sub>
        <sin>
          <add>
            <time/>
            <segment_ID/>
          </add>
        </sin>
        <div>
          <const value="1.9371422812233907"/>
          <time/>
        </div>
      </sub>
    </add>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
