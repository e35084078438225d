<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="12" fitness="68.12491285331126" valid="true" heading_deg="51.246463730556734"/>
  <GenH>
    <sub>
      <sin>
        <cos>
          <Pi/>
        </cos>
      </sin>
      <div>
        <const value="0.8725693332584152"/>
        <segment_ID/>
      </div>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <div>
        <sin>
          <Pi/>
        </sin>
        <Pi/>
      </div>
      <div>
        <segment_ID/>
        <time/>
      </div>
    </mul>
  </GenV>
</genome>
