<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="0" fitness="16.432140701046816" valid="true" heading_deg="87.01674485450557"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <mul>
        <div>
          <Pi/>
          <const value="0.7703001059914845"/>
        </div>
        <Pi/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <add>
      <sub>
        <div>
          <segment_ID/>
          <ADF/>
        </div>
        <sub>
          <const value="0.2930858514681072"/>
          <Pi/>
        </sub>
      </sub>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
