<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="29" fitness="91.13495528070338" valid="true" heading_deg="23.465024351388173"/>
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
          <sub>
            <Pi/>
            <sin>
              <ADF/>
            </sin>
          </sub>
        </cos>
      </mul>
    </sin>
  </GenV>
</genome>
