<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="20" fitness="43.70403455456951" valid="true" heading_deg="89.38724181111783"/>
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
        <div>
          <mul>
            <time/>
            <const value="1.982077632971387"/>
          </mul>
          <ADF/>
        </div>
        <sin>
          <const value="0.8252138554698873"/>
        </sin>
      </sub>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
