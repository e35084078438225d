<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="13" fitness="94.20748428652682" valid="true" heading_deg="4.84904234033007"/>
  <GenH>
    <div>
      <sub>
        <add>
          <sin>
            <const value="0.4368593690800431"/>
          </sin>
          <mul>
            <segment_ID/>
            <time/>
          </mul>
        </add>
        <sin>
          <sin>
            <const value="0.8097123958427601"/>
          </sin>
        </sin>
      </sub>
      <cos>
        <sub>
          <add>
            <segment_ID/>
            <time/>
          </add>
          <mul>
            <time/>
            <div>
              <sin>
                <sin>
                  <const value="0.8597489826583251"/>
                </sin>
              </sin>
              <div>
                <add>
                  <const value="1.5932905949284653"/>
                  <Pi/>
                </add>
                <Pi/>
              </div>
            </div>
          </mul>
        </sub>
      </cos>
    </div>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <Pi/>
        <time/>
      </mul>
    </sin>
  </GenV>
</genome>
