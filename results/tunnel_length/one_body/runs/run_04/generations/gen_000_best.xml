<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="0" fitness="8.809287250002585" valid="true" heading_deg="55.39708543946645"/>
  <GenH>
    <add>
      <cos>
        <div>
          <Pi/>
          <segment_ID/>
        </div>
      </cos>
      <add>
        <sub>
          <const value="0.4235938470206084"/>
          <Pi/>
        </sub>
        <cos>
          <time/>
        </cos>
      </add>
    </add>
  </GenH>
  <GenV>
    <div>
      <add>
        <sub>
          <Pi/>
          <const value="1.4109185469115924"/>
        </sub>
        <cos>
          <Pi/>
        </cos>
      </add>
      <mul>
        <cos>
          <time/>
        </cos>
        <sin>
          <ADF/>
        </sin>
      </mul>
    </div>
  </GenV>
</genome>
