<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="1" fitness="13.109541102432553" valid="true" heading_deg="23.886466674500383"/>
  <GenH>
    <sub>
      <div>
        <time/>
        <const value="1.3492975566741066"/>
      </div>
      <sub>
        <segment_ID/>
        <segment_ID/>
      </sub>
    </sub>
  </GenH>
  <GenV>
    <div>
      <segment_ID/>
      <sin>
        <add>
          <add>
            <time/>
            <Pi/>
          </add>
          <segment_ID/>
        </add>
      </sin>
    </div>
  </GenV>
</genome>
