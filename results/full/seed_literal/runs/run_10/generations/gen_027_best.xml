<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="27" fitness="91.84436310899575" valid="true" heading_deg="29.60078382907791"/>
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
            <sub>
              <sin>
                <Pi/>
              </sin>
              <sin>
                <Pi/>
              </sin>
            </sub>
          </sin>
        </cos>
      </add>
    </div>
  </GenH>
  <GenV>
    <ADF/>
  </GenV>
</genome>
