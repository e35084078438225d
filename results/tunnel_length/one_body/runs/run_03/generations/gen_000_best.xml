<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="0" fitness="4.633363834028777" valid="true" heading_deg="37.48835053508557"/>
  <GenH>
    <sub>
      <div>
        <const value="0.2830313933784592"/>
        <time/>
      </div>
      <sub>
        <time/>
        <const value="1.0426834208986127"/>
      </sub>
    </sub>
  </GenH>
  <GenV>
    <cos>
      <ADF/>
    </cos>
  </GenV>
</genome>
