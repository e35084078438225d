<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="17" fitness="97.41772408089516" valid="true" heading_deg="86.14386945119287"/>
  <GenH>
    <sin>
      <sub>
        <const value="0.2786445644002882"/>
        <time/>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <div>
      <mul>
        <sub>
          <sub>
            <cos>
              <sin>
                <const value="1.2843725553524268"/>
              </sin>
            </cos>
            <sin>
              <div>
                <mul>
                  <Pi/>
                  <div>
                    <segment_ID/>
                    <const value="1.3621331625908022"/>
                  </div>
                </mul>
                <mul>
                  <time/>
                  <const value="0.5027037124081284"/>
                </mul>
              </div>
            </sin>
          </sub>
          <time/>
        </sub>
        <div>
          <cos>
            <time/>
          </cos>
          <cos>
            <segment_ID/>
          </cos>
        </div>
      </mul>
      <Pi/>
    </div>
  </GenV>
</genome>
