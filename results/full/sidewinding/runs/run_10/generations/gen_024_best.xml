<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="24" fitness="60.65931170168282" valid="true" heading_deg="81.1954584760523"/>
  <GenH>
    <div>
      <mul>
        <Pi/>
        <segment_ID/>
      </mul>
      <div>
        <segment_ID/>
        <cos>
          <time/>
        </cos>
      </div>
    </div>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
