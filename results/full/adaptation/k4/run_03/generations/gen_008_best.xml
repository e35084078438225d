<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="8" fitness="14.105978312087808" valid="true" heading_deg="15.242418580685886"/>
  <GenH>
    <sin>
      <add>
        <const value="1.5133978314962147"/>
        <sub>
          <Pi/>
          <const value="1.8760990296144215"/>
        </sub>
      </add>
    </sin>
  </GenH>
  <GenV>
    <sub>
      <add>
        <cos>
          <sub>
            <const value="0.18171029338577993"/>
            <time/>
          </sub>
        </cos>
        <ADF/>
      </add>
      <cos>
        <segment_ID/>
      </cos>
    </sub>
  </GenV>
</genome>
