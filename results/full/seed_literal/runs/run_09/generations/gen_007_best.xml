<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="7" fitness="73.94458831565461" valid="true" heading_deg="28.600522450779746"/>
  <GenH>
    <sin>
      <sin>
        <sub>
          <segment_ID/>
          <add>
            <sub>
              <time/>
              <const value="0.9466894243899469"/>
            </sub>
            <sin>
              <Pi/>
            </sin>
          </add>
        </sub>
      </sin>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <div>
          <sin>
            <time/>
          </sin>
          <add>
            <sin>
              <Pi/>
            </sin>
            <add>
              <const value="0.34113808344522223"/>
              <const value="0.42804590661663355"/>
            </add>
          </add>
        </div>
      </sin>
    </sin>
  </GenV>
</genome>
