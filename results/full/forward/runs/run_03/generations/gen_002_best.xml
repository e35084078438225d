<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="2" fitness="7.279598721392262" valid="true" heading_deg="42.46985433524856"/>
  <GenH>
    <sin>
      <sub>
        <cos>
          <time/>
        </cos>
        <cos>
          <const value="0.34012993827434523"/>
        </cos>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <div>
      <sub>
        <ADF/>
        <segment_ID/>
      </sub>
      <segment_ID/>
    </div>
  </GenV>
</genome>
