<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="0" fitness="8.579416522984275" valid="true" heading_deg="60.23156770836042"/>
  <GenH>
    <sin>
      <time/>
    </sin>
  </GenH>
  <GenV>
    <div>
      <Pi/>
      <Pi/>
    </div>
  </GenV>
</genome>
