<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="3" fitness="12.889205945514393" valid="true" heading_deg="4.414138711564206"/>
  <GenH>
    <div>
      <sub>
        <add>
          <const value="1.5063570248291729"/>
          <segment_ID/>
        </add>
        <sin>
          <sub>
            <time/>
            <const value="1.6308950398183102"/>
          </sub>
        </sin>
      </sub>
      <sin>
        <sin>
          <sin>
            <const value="0.26173224813906915"/>
          </sin>
        </sin>
      </sin>
    </div>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <div>
          <add>
            <ADF/>
            <time/>
          </add>
          <ADF/>
        </div>
      </sin>
    </sin>
  </GenV>
</genome>
