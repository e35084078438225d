<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="14" fitness="20.620009264054026" valid="true" heading_deg="64.54456142791551"/>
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
            <sin>
              <Pi/>
            </sin>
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
