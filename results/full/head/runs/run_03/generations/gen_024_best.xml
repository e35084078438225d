<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="24" fitness="71.54746516684484" valid="true" heading_deg="47.16331888758945"/>
  <GenH>
    <sin>
      <cos>
        <Pi/>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <Pi/>
    </sin>
  </GenV>
</genome>
