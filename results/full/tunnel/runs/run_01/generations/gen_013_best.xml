<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="13" fitness="24.989278929667424" valid="true" heading_deg="5.067222743152195"/>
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
            <mul>
              <const value="0.49905395215575155"/>
              <segment_ID/>
            </mul>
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
              <cos>
                <const value="1.634841904256895"/>
              </cos>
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
