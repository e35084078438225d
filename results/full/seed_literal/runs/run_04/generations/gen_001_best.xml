<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="1" fitness="52.52498109315786" valid="true" heading_deg="86.74424913013377"/>
  <GenH>
    <sin>
      <time/>
    </sin>
  </GenH>
  <GenV>
    <div>
      <mul>
        <sub>
          <Pi/>
          <time/>
        </sub>
        <div>
          <cos>
            <time/>
          </cos>
          <cos>
            <segment_ID/>
          </cos>
        </div>
      </mul>
      <Pi/>
    </div>
  </GenV>
</genome>
