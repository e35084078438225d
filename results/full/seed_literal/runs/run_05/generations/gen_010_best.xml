<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="10" fitness="66.62679019287425" valid="true" heading_deg="88.07625820060741"/>
  <GenH>
    <cos>
      <add>
        <sub>
          <cos>
            <segment_ID/>
          </cos>
          <sin>
            <segment_ID/>
          </sin>
        </sub>
        <add>
          <time/>
          <Pi/>
        </add>
      </add>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <time/>
    </cos>
  </GenV>
</genome>
