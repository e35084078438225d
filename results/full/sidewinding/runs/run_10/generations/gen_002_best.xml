<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="2" fitness="13.74599887333362" valid="true" heading_deg="46.822935334084235"/>
  <GenH>
    <sin>
      <div>
        <time/>
        <segment_ID/>
      </div>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <ADF/>
    </sin>
  </GenV>
</genome>
