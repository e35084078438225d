<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="17" fitness="33.92474273533225" valid="true" heading_deg="1.7299237867994273"/>
  <GenH>
    <cos>
      <add>
        <add>
          <sub>
            <add>
              <segment_ID/>
              <const value="0.07102656917925376"/>
            </add>
            <div>
              <time/>
              <Pi/>
            </div>
          </sub>
          <segment_ID/>
        </add>
        <Pi/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <div>
      <mul>
        <mul>
          <add>
            <div>
              <const value="1.6134875322764712"/>
              <Pi/>
            </div>
            <sin>
              <time/>
            </sin>
          </add>
          <cos>
            <add>
              <div>
                <const value="1.6134875322764712"/>
                <Pi/>
              </div>
              <sin>
                <time/>
              </sin>
            </add>
          </cos>
        </mul>
        <mul>
          <mul>
            <add>
              <div>
                <const value="1.6134875322764712"/>
                <Pi/>
              </div>
              <sin>
                <time/>
              </sin>
            </add>
            <sin>
              <sin>
                <const value="0.32715355518419487"/>
              </sin>
            </sin>
          </mul>
          <add>
            <sin>
              <time/>
            </sin>
            <div>
              <add>
                <Pi/>
                <const value="1.7373930522376704"/>
              </add>
              <div>
                <const value="0.33435934287308866"/>
                <segment_ID/>
              </div>
            </div>
          </add>
        </mul>
      </mul>
      <add>
        <time/>
        <Pi/>
      </add>
    </div>
  </GenV>
</genome>
