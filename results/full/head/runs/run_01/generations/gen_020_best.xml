<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="20" fitness="68.39585621430513" valid="true" heading_deg="89.99999999959756"/>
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
        <sub>
          <ADF/>
          <ADF/>
        </sub>
      </sin>
    </sin>
  </GenV>
</genome>
