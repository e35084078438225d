<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="22" fitness="68.8372990568519" valid="true" heading_deg="89.99999999643978"/>
  <GenH>
    <sin>
      <sin>
        <cos>
          <Pi/>
        </cos>
      </sin>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <Pi/>
      </sin>
    </sin>
  </GenV>
</genome>
