<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="16" fitness="43.26496573867388" valid="true" heading_deg="89.61624532421563"/>
  <GenH>
    <sin>
      <sub>
        <time/>
        <sin>
          <Pi/>
        </sin>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <cos>
        <time/>
      </cos>
    </sin>
  </GenV>
</genome>
