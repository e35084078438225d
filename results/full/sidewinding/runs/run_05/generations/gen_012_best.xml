<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="12" fitness="36.31009797630841" valid="true" heading_deg="86.33730695416473"/>
  <GenH>
    <add>
      <sin>
        <time/>
      </sin>
      <div>
        <cos>
          <time/>
        </cos>
        <sub>
          <const value="0.6646456354505723"/>
          <segment_ID/>
        </sub>
      </div>
    </add>
  </GenH>
  <GenV>
    <mul>
      <cos>
        <time/>
      </cos>
      <sin>
        <mul>
          <Pi/>
          <const value="0.7696407123735702"/>
        </mul>
      </sin>
    </mul>
  </GenV>
</genome>
