<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="14" fitness="96.9278134820364" valid="true" heading_deg="48.75588773109099"/>
  <GenH>
    <sin>
      <sin>
        <sub>
          <segment_ID/>
          <add>
            <div>
              <time/>
              <Pi/>
            </div>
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
            <sub>
              <add>
                <const value="0.1218780217500115"/>
                <ADF/>
              </add>
              <ADF/>
            </sub>
          </add>
          <add>
            <segment_ID/>
            <mul>
              <time/>
              <const value="1.2310607870096981"/>
            </mul>
          </add>
        </div>
      </add>
    </sin>
  </GenV>
</genome>
