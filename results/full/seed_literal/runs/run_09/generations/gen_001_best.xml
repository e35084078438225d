<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="1" fitness="51.969266129503815" valid="true" heading_deg="34.652053957811304"/>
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
      <add>
        <ADF/>
        <div>
          <add>
            <ADF/>
            <div>
              <ADF/>
              <Pi/>
            </div>
          </add>
          <add>
            <sub>
              <ADF/>
              <const value="0.5463296041280945"/>
            </sub>
            <add>
              <time/>
              <segment_ID/>
            </add>
          </add>
        </div>
      </add>
    </sin>
  </GenV>
</genome>
