<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="17" fitness="99.19917653533861" valid="true" heading_deg="5.282801480158394"/>
  <GenH>
    <sin>
      <mul>
        <const value="0.41105371393688706"/>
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
      <div>
        <Pi/>
        <segment_ID/>
      </div>
    </mul>
  </GenV>
</genome>
