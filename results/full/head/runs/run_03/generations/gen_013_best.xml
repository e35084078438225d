<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="13" fitness="68.39585621430513" valid="true" heading_deg="89.99999999959756"/>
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
    <sub>
      <Pi/>
      <Pi/>
    </sub>
  </GenV>
</genome>
