<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="2" fitness="10.66383050969205" valid="true" heading_deg="4.826829834931949"/>
  <GenH>
    <sin>
      <cos>
        <sin>
          <time/>
        </sin>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <add>
        <ADF/>
        <time/>
      </add>
    </cos>
  </GenV>
</genome>
