<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="0" fitness="33.645131915463054" valid="true" heading_deg="57.390074127505834"/>
  <GenH>
    <sin>
      <mul>
        <sin>
          <cos>
            <segment_ID/>
          </cos>
        </sin>
        <add>
          <sin>
            <const value="0.8597489826583251"/>
          </sin>
          <sin>
            <const value="1.45053513717523"/>
          </sin>
        </add>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <add>
        <add>
          <sub>
            <ADF/>
            <ADF/>
          </sub>
          <sub>
            <ADF/>
            <time/>
          </sub>
        </add>
        <cos>
          <sin>
            <time/>
          </sin>
        </cos>
      </add>
    </cos>
  </GenV>
</genome>
