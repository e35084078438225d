<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="25" fitness="43.60713154941674" valid="true" heading_deg="51.78776964970511"/>
  <GenH>
    <div>
      <sin>
        <sub>
          <sub>
            <Pi/>
            <time/>
          </sub>
          <sin>
            <segment_ID/>
          </sin>
        </sub>
      </sin>
      <mul>
        <Pi/>
        <Pi/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <add>
      <add>
        <sub>
          <div>
            <segment_ID/>
            <ADF/>
          </div>
          <mul>
            <const value="1.200607253687936"/>
            <Pi/>
          </mul>
        </sub>
        <const value="0.1128413254000411"/>
      </add>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
