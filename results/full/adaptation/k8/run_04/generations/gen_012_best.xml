<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="12" fitness="21.701330438775276" valid="true" heading_deg="44.87840959149101"/>
  <GenH>
    <sub>
      <div>
        <time/>
        <const value="1.3492975566741066"/>
      </div>
      <sin>
        <Pi/>
      </sin>
    </sub>
  </GenH>
  <GenV>
    <div>
      <sin>
        <const value="1.2843725553524268"/>
      </sin>
      <sin>
        <add>
          <sub>
            <ADF/>
            <const value="1.737669321473655"/>
          </sub>
          <segment_ID/>
        </add>
      </sin>
    </div>
  </GenV>
</genome>
