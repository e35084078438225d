<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="1" fitness="40.47201088254136" valid="true" heading_deg="26.941676477573747"/>
  <GenH>
    <sin>
      <sub>
        <segment_ID/>
        <time/>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <div>
      <ADF/>
      <Pi/>
    </div>
  </GenV>
</genome>
