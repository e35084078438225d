<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="0" fitness="6.846565582935756" valid="true" heading_deg="66.14829470985974"/>
  <GenH>
    <cos>
      <sub>
        <sin>
          <cos>
            <const value="0.7657688592291072"/>
          </cos>
        </sin>
        <sub>
          <add>
            <segment_ID/>
            <Pi/>
          </add>
          <cos>
            <const value="1.6340952442913201"/>
          </cos>
        </sub>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <mul>
        <div>
          <add>
            <segment_ID/>
            <segment_ID/>
          </add>
          <sin>
            <ADF/>
          </sin>
        </div>
        <sin>
          <sub>
            <time/>
            <segment_ID/>
          </sub>
        </sin>
      </mul>
    </cos>
  </GenV>
</genome>
