<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="1" fitness="24.404387014173867" valid="true" heading_deg="71.45002458283865"/>
  <GenH>
    <sin>
      <time/>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <mul>
        <Pi/>
        <ADF/>
      </mul>
      <sin>
        <segment_ID/>
      </sin>
    </mul>
  </GenV>
</genome>
