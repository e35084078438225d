<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="3" fitness="14.697137512056052" valid="true" heading_deg="5.100240884471321"/>
  <GenH>
    <add>
      <mul>
        <cos>
          <Pi/>
        </cos>
        <mul>
          <add>
            <segment_ID/>
            <time/>
          </add>
          <add>
            <const value="0.3092001059769838"/>
            <Pi/>
          </add>
        </mul>
      </mul>
      <div>
        <sin>
          <Pi/>
        </sin>
        <div>
          <const value="1.779250104436812"/>
          <time/>
        </div>
      </div>
    </add>
  </GenH>
  <GenV>
    <add>
      <div>
        <sin>
          <const value="0.7483071243962716"/>
        </sin>
        <sub>
          <ADF/>
          <segment_ID/>
        </sub>
      </div>
      <mul>
        <add>
          <segment_ID/>
          <segment_ID/>
        </add>
        <sin>
          <time/>
        </sin>
      </mul>
    </add>
  </GenV>
</genome>
