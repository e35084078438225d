<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="5" fitness="20.361861224462885" valid="true" heading_deg="80.56425460357815"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <mul>
        <div>
          <Pi/>
          <const value="0.7703001059914845"/>
        </div>
        <Pi/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <add>
      <sub>
        <div>
          <segment_ID/>
          <ADF/>
        </div>
        <cos>
          <mul>
            <Pi/>
            <time/>
          </mul>
        </cos>
      </sub>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
