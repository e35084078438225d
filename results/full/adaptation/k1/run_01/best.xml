<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="25" fitness="47.22280130588373" valid="true" heading_deg="81.06899479711157"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <mul>
        <div>
          <Pi/>
          <cos>
            <add>
              <mul>
                <div>
                  <Pi/>
                  <sin>
                    <cos>
                      <sin>
                        <time/>
                      </sin>
                    </cos>
                  </sin>
                </div>
                <Pi/>
              </mul>
              <segment_ID/>
            </add>
          </cos>
        </div>
        <Pi/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <add>
      <sub>
        <sin>
          <const value="0.8252138554698873"/>
        </sin>
        <add>
          <div>
            <segment_ID/>
            <ADF/>
          </div>
          <const value="0.1128413254000411"/>
        </add>
      </sub>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
