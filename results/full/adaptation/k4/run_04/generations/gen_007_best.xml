<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="7" fitness="16.729217577060712" valid="true" heading_deg="84.76718575581518"/>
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
      <segment_ID/>
      <ADF/>
    </mul>
  </GenV>
</genome>
