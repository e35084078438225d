<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="18" fitness="55.31341798654216" valid="true" heading_deg="86.3721183792427"/>
  <GenH>
    <add>
      <cos>
        <add>
          <Pi/>
          <Pi/>
        </add>
      </cos>
      <div>
        <sub>
          <add>
            <div>
              <segment_ID/>
              <const value="0.13726130343831078"/>
            </div>
            <sub>
              <sin>
                <cos>
                  <cos>
                    <segment_ID/>
                  </cos>
                </cos>
              </sin>
              <cos>
                <const value="0.677179755678913"/>
              </cos>
            </sub>
          </add>
          <div>
            <div>
              <sin>
                <mul>
                  <Pi/>
                  <time/>
                </mul>
              </sin>
              <sub>
                <const value="0.07355692350526466"/>
                <const value="0.9785565209955343"/>
              </sub>
            </div>
            <sub>
              <add>
                <cos>
                  <sin>
                    <const value="1.3491958095506573"/>
                  </sin>
                </cos>
                <sub>
                  <add>
                    <const value="1.2440674479899543"/>
                    <time/>
                  </add>
                  <cos>
                    <const value="0.677179755678913"/>
                  </cos>
                </sub>
              </add>
              <div>
                <div>
                  <mul>
                    <segment_ID/>
                    <time/>
                  </mul>
                  <sub>
                    <const value="0.07355692350526466"/>
                    <const value="0.9785565209955343"/>
                  </sub>
                </div>
                <mul>
                  <sin>
                    <const value="1.3491958095506573"/>
                  </sin>
                  <add>
                    <time/>
                    <time/>
                  </add>
                </mul>
              </div>
            </sub>
          </div>
        </sub>
        <sin>
          <time/>
        </sin>
      </div>
    </add>
  </GenH>
  <GenV>
    <add>
      <cos>
        <time/>
      </cos>
      <div>
        <div>
          <add>
            <mul>
              <segment_ID/>
              <cos>
                <const value="0.697985710697111"/>
              </cos>
            </mul>
            <sin>
              <segment_ID/>
            </sin>
          </add>
          <mul>
            <ADF/>
            <Pi/>
          </mul>
        </div>
        <sub>
          <Pi/>
          <segment_ID/>
        </sub>
      </div>
    </add>
  </GenV>
</genome>
