<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="5" fitness="25.260950258136436" valid="true" heading_deg="24.442848172106117"/>
  <GenH>
    <sin>
      <sub>
        <add>
          <Pi/>
          <segment_ID/>
        </add>
        <sub>
          <time/>
          <segment_ID/>
        </sub>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <sin>
          <ADF/>
        </sin>
        <add>
          <const value="1.0979595663455237"/>
          <ADF/>
        </add>
      </mul>
    </sin>
  </GenV>
</genome>
