<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="16" fitness="12.350031703671846" valid="true" heading_deg="26.201501877764382"/>
  <GenH>
    <add>
      <div>
        <const value="1.505048640508808"/>
        <sin>
          <Pi/>
        </sin>
      </div>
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
    <sub>
      <const value="1.7382129039755372"/>
      <div>
        <time/>
        <sub>
          <add>
            <Pi/>
            <segment_ID/>
          </add>
          <Pi/>
        </sub>
      </div>
    </sub>
  </GenV>
</genome>
