<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="19" fitness="16.729217577060712" valid="true" heading_deg="84.76718575581518"/>
  <GenH>
    <cos>
      <div>
        <time/>
        <Pi/>
      </div>
    </cos>
  </GenH>
  <GenV>
    <mul>
      <ADF/>
      <segment_ID/>
    </mul>
  </GenV>
</genome>
