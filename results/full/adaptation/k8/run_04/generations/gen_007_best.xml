<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="7" fitness="18.997617793781497" valid="true" heading_deg="2.128536648477946"/>
  <GenH>
    <cos>
      <add>
        <segment_ID/>
        <segment_ID/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <div>
      <segment_ID/>
      <sin>
        <add>
          <add>
            <time/>
            <Pi/>
          </add>
          <segment_ID/>
        </add>
      </sin>
    </div>
  </GenV>
</genome>
