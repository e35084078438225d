<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="5" fitness="9.419216440722032" valid="true" heading_deg="89.83396937835126"/>
  <GenH>
    <add>
      <div>
        <sin>
          <const value="0.8917124227228639"/>
        </sin>
        <cos>
          <time/>
        </cos>
      </div>
      <div>
        <sub>
          <const value="0.7991570784819189"/>
          <segment_ID/>
        </sub>
        <div>
          <Pi/>
          <Pi/>
        </div>
      </div>
    </add>
  </GenH>
  <GenV>
    <div>
      <sin>
        <div>
          <time/>
          <time/>
        </div>
      </sin>
      <sin>
        <mul>
          <ADF/>
          <Pi/>
        </mul>
      </sin>
    </div>
  </GenV>
</genome>
