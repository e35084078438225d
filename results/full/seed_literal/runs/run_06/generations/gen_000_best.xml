<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="0" fitness="16.025126270986057" valid="true" heading_deg="5.436253545200799"/>
  <GenH>
    <sub>
      <const value="1.981066305048035"/>
      <segment_ID/>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <Pi/>
      <time/>
    </mul>
  </GenV>
</genome>
