<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="4" fitness="21.45117641038799" valid="true" heading_deg="1.9862617460100864"/>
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
            <const value="0.47445098198056934"/>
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
