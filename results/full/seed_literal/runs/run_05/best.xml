<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="15" fitness="122.16550476931945" valid="true" heading_deg="4.008440359906294"/>
  <GenH>
    <div>
      <sub>
        <add>
          <sin>
            <const value="0.4368593690800431"/>
          </sin>
          <mul>
            <add>
              <segment_ID/>
              <time/>
            </add>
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
