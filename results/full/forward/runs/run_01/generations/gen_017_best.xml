<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="17" fitness="22.57197556817017" valid="true" heading_deg="57.90102454328522"/>
  <GenH>
    <mul>
      <div>
        <sin>
          <const value="0.3568792196306929"/>
        </sin>
        <Pi/>
      </div>
      <cos>
        <sub>
          <add>
            <add>
              <time/>
              <segment_ID/>
            </add>
            <const value="1.870199143926622"/>
          </add>
          <sin>
            <Pi/>
          </sin>
        </sub>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <ADF/>
    </sin>
  </GenV>
</genome>
