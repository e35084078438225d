<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="8" fitness="10.304611119411492" valid="true" heading_deg="28.635528757321573"/>
  <GenH>
    <sin>
      <sub>
        <cos>
          <const value="1.1204242272006506"/>
        </cos>
        <mul>
          <const value="1.1204242272006506"/>
          <segment_ID/>
        </mul>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <mul>
        <sin>
          <sin>
            <sub>
              <sub>
                <Pi/>
                <Pi/>
              </sub>
              <mul>
                <const value="1.8000163192296204"/>
                <const value="1.0085341520135533"/>
              </mul>
            </sub>
          </sin>
        </sin>
        <div>
          <cos>
            <segment_ID/>
          </cos>
          <cos>
            <sub>
              <time/>
              <segment_ID/>
            </sub>
          </cos>
        </div>
      </mul>
    </cos>
  </GenV>
</genome>
