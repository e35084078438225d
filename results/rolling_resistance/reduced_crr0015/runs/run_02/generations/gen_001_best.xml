<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="1" fitness="8.550456008602257" valid="true" heading_deg="73.66426965567773"/>
  <GenH>
    <div>
      <time/>
      <const value="0.7828911398938814"/>
    </div>
  </GenH>
  <GenV>
    <sin>
      <cos>
        <ADF/>
      </cos>
    </sin>
  </GenV>
</genome>
