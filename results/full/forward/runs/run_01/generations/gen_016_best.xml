<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="16" fitness="21.966098788657266" valid="true" heading_deg="59.72464274166031"/>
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
          <cos>
            <const value="1.4237796646123442"/>
          </cos>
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
