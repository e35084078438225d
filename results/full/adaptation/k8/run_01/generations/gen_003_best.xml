<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="3" fitness="15.837047518607484" valid="true" heading_deg="0.13833321069653193"/>
  <GenH>
    <sin>
      <add>
        <mul>
          <sin>
            <time/>
          </sin>
          <cos>
            <segment_ID/>
          </cos>
        </mul>
        <sin>
          <sub>
            <time/>
            <segment_ID/>
          </sub>
        </sin>
      </add>
    </sin>
  </GenH>
  <GenV>
    <add>
      <const value="1.394356833119923"/>
      <Pi/>
    </add>
  </GenV>
</genome>
