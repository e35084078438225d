<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="10" fitness="23.68147701752036" valid="true" heading_deg="0.2796470074929516"/>
  <GenH>
    <cos>
      <div>
        <cos>
          <sub>
            <time/>
            <time/>
          </sub>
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
        <add>
          <sub>
            <time/>
            <cos>
              <const value="0.6270036008865987"/>
            </cos>
          </sub>
          <div>
            <ADF/>
            <ADF/>
          </div>
        </add>
        <add>
          <add>
            <time/>
            <const value="1.0602672748190036"/>
          </add>
          <div>
            <const value="0.3415123144063108"/>
            <div>
              <const value="0.3415123144063108"/>
              <segment_ID/>
            </div>
          </div>
        </add>
      </sub>
    </cos>
  </GenV>
</genome>
