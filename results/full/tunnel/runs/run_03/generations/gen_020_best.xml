<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="20" fitness="31.8923049899449" valid="true" heading_deg="0.20101915074570637"/>
  <GenH>
    <cos>
      <div>
        <cos>
          <const value="0.2830313933784592"/>
        </cos>
        <sin>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
        </sin>
      </div>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <sub>
          <sin>
            <sin>
              <ADF/>
            </sin>
          </sin>
          <add>
            <Pi/>
            <time/>
          </add>
        </sub>
        <add>
          <add>
            <time/>
            <const value="1.0602672748190036"/>
          </add>
          <ADF/>
        </add>
      </sub>
    </cos>
  </GenV>
</genome>
