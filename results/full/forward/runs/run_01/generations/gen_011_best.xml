<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="11" fitness="13.537090857373265" valid="true" heading_deg="19.529620264702768"/>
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
    <sub>
      <ADF/>
      <ADF/>
    </sub>
  </GenV>
</genome>
