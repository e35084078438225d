<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="14" fitness="31.73950037029827" valid="true" heading_deg="0.4547039043443224"/>
  <GenH>
    <cos>
      <add>
        <add>
          <sub>
            <add>
              <segment_ID/>
              <const value="0.07102656917925376"/>
            </add>
            <div>
              <time/>
              <Pi/>
            </div>
          </sub>
          <segment_ID/>
        </add>
        <Pi/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <add>
      <sin>
        <time/>
      </sin>
      <sin>
        <time/>
      </sin>
    </add>
  </GenV>
</genome>
