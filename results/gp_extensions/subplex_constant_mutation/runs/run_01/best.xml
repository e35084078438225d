<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="12" fitness="36.25914261828919" valid="true" heading_deg="87.00775638926235"/>
  <GenH>
    <cos>
      <add>
        <add>
          <sub>
            <const value="1.2827696771800836"/>
            <time/>
          </sub>
          <div>
            <const value="1.0995466861041328"/>
            <sin>
              <add>
                <const value="0.46882259323574993"/>
                <Pi/>
              </add>
            </sin>
          </div>
        </add>
        <div>
          <const value="1.0995466861041328"/>
          <segment_ID/>
        </div>
      </add>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <sub>
        <Pi/>
        <time/>
      </sub>
    </sin>
  </GenV>
</genome>
