<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="1" fitness="9.160592468607556" valid="true" heading_deg="47.43164253443768"/>
  <GenH>
    <mul>
      <sin>
        <time/>
      </sin>
      <div>
        <time/>
        <Pi/>
      </div>
    </mul>
  </GenH>
  <GenV>
    <cos>
      <const value="0.6223727643611261"/>
    </cos>
  </GenV>
</genome>
