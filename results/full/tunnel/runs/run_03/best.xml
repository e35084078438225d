<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="24" fitness="40.763380649446894" valid="true" heading_deg="2.7624142085601697"/>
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
    <div>
      <const value="0.3415123144063108"/>
      <ADF/>
    </div>
  </GenV>
</genome>
