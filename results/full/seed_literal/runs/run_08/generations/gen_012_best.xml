<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="12" fitness="82.73255142059368" valid="true" heading_deg="30.34763426813758"/>
  <GenH>
    <sin>
      <add>
        <segment_ID/>
        <add>
          <add>
            <time/>
            <segment_ID/>
          </add>
          <sin>
            <const value="1.248173022682273"/>
          </sin>
        </add>
      </add>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <sin>
          <ADF/>
        </sin>
        <cos>
          <ADF/>
        </cos>
      </mul>
    </sin>
  </GenV>
</genome>
