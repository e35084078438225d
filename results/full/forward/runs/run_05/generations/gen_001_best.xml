<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="1" fitness="15.880604238533918" valid="true" heading_deg="36.06642194548904"/>
  <GenH>
    <cos>
      <div>
        <const value="0.35524828678037146"/>
        <Pi/>
      </div>
    </cos>
  </GenH>
  <GenV>
    <sub>
      <add>
        <ADF/>
        <const value="0.20828430842721501"/>
      </add>
      <cos>
        <time/>
      </cos>
    </sub>
  </GenV>
</genome>
