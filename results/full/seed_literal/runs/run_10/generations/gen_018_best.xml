<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="18" fitness="89.30583267133649" valid="true" heading_deg="15.638665640246685"/>
  <GenH>
    <div>
      <cos>
        <sub>
          <segment_ID/>
          <time/>
        </sub>
      </cos>
      <add>
        <const value="1.8153516122158142"/>
        <cos>
          <sin>
            <add>
              <time/>
              <segment_ID/>
            </add>
          </sin>
        </cos>
      </add>
    </div>
  </GenH>
  <GenV>
    <ADF/>
  </GenV>
</genome>
