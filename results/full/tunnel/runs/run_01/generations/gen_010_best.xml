<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="10" fitness="14.768809132682762" valid="true" heading_deg="2.6040280898695416"/>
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
      <cos>
        <ADF/>
      </cos>
      <sin>
        <time/>
      </sin>
    </add>
  </GenV>
</genome>
