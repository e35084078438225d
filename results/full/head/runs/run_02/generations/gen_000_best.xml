<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="7.137421172098195" valid="true" heading_deg="58.045049755089245"/>
  <GenH>
    <sin>
      <cos>
        <cos>
          <Pi/>
        </cos>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <sub>
        <div>
          <const value="0.12274106379988314"/>
          <time/>
        </div>
        <sin>
          <time/>
        </sin>
      </sub>
      <div>
        <add>
          <time/>
          <ADF/>
        </add>
        <cos>
          <ADF/>
        </cos>
      </div>
    </mul>
  </GenV>
</genome>
