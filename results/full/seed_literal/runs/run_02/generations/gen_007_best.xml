<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="7" fitness="79.76275747627734" valid="true" heading_deg="48.05809732660378"/>
  <GenH>
    <sin>
      <add>
        <mul>
          <cos>
            <const value="0.41105371393688706"/>
          </cos>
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
        <mul>
          <sub>
            <div>
              <Pi/>
              <time/>
            </div>
            <const value="1.2206308450130443"/>
          </sub>
          <Pi/>
        </mul>
      </add>
    </sin>
  </GenH>
  <GenV>
    <div>
      <sub>
        <ADF/>
        <Pi/>
      </sub>
      <ADF/>
    </div>
  </GenV>
</genome>
