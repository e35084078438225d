<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="29" fitness="25.729423193932345" valid="true" heading_deg="1.935079550759881"/>
  <GenH>
    <const value="0.2083885191243089"/>
  </GenH>
  <GenV>
    <sin>
      <sub>
        <time/>
        <sub>
          <const value="1.7382129039755372"/>
          <div>
            <time/>
            <add>
              <sub>
                <div>
                  <time/>
                  <sub>
                    <add>
                      <Pi/>
                      <segment_ID/>
                    </add>
                    <Pi/>
                  </sub>
                </div>
                <Pi/>
              </sub>
              <cos>
                <ADF/>
              </cos>
            </add>
          </div>
        </sub>
      </sub>
    </sin>
  </GenV>
</genome>
