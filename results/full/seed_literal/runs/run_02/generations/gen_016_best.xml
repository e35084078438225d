<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="16" fitness="89.70204834094926" valid="true" heading_deg="0.448422039850333"/>
  <GenH>
    <sin>
      <mul>
        <const value="0.41105371393688706"/>
        <add>
          <add>
            <segment_ID/>
            <Pi/>
          </add>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
        </add>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <Pi/>
      </sin>
      <mul>
        <ADF/>
        <segment_ID/>
      </mul>
    </mul>
  </GenV>
</genome>
