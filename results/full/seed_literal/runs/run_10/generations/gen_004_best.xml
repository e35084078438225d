<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="4" fitness="50.61576704368804" valid="true" heading_deg="5.826635556729569"/>
  <GenH>
    <cos>
      <mul>
        <add>
          <sub>
            <const value="1.9324655141477252"/>
            <segment_ID/>
          </sub>
          <mul>
            <time/>
            <const value="1.0217900402106814"/>
          </mul>
        </add>
        <sin>
          <sin>
            <time/>
          </sin>
        </sin>
      </mul>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <sub>
          <const value="1.6429163055743852"/>
          <time/>
        </sub>
        <add>
          <segment_ID/>
          <segment_ID/>
        </add>
      </sub>
    </cos>
  </GenV>
</genome>
