<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="3" fitness="47.45636205267226" valid="true" heading_deg="0.1669071584998219"/>
  <GenH>
    <sin>
      <sub>
        <add>
          <segment_ID/>
          <time/>
        </add>
        <Pi/>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <add>
      <sub>
        <sin>
          <ADF/>
        </sin>
        <mul>
          <ADF/>
          <time/>
        </mul>
      </sub>
      <sub>
        <add>
          <sub>
            <segment_ID/>
            <const value="0.058011954042449076"/>
          </sub>
          <ADF/>
        </add>
        <Pi/>
      </sub>
    </add>
  </GenV>
</genome>
