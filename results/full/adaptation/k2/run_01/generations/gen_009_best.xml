<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="9" fitness="21.91912282637352" valid="true" heading_deg="83.13947967012608"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <mul>
        <mul>
          <Pi/>
          <cos>
            <sin>
              <Pi/>
            </sin>
          </cos>
        </mul>
        <Pi/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <add>
      <add>
        <sub>
          <div>
            <segment_ID/>
            <ADF/>
          </div>
          <mul>
            <const value="1.200607253687936"/>
            <Pi/>
          </mul>
        </sub>
        <const value="0.1128413254000411"/>
      </add>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
