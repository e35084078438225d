<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="10" fitness="66.05741923025326" valid="true" heading_deg="75.2131957286898"/>
  <GenH>
    <sin>
      <cos>
        <Pi/>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <sub>
      <Pi/>
      <Pi/>
    </sub>
  </GenV>
</genome>
