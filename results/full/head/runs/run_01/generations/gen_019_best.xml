<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="19" fitness="64.80422925371694" valid="true" heading_deg="89.99999996896634"/>
  <GenH>
    <mul>
      <div>
        <const value="1.8277735479511095"/>
        <Pi/>
      </div>
      <cos>
        <Pi/>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <sub>
      <segment_ID/>
      <segment_ID/>
    </sub>
  </GenV>
</genome>
