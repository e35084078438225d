<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="14" fitness="43.938663376409544" valid="true" heading_deg="1.7078557879285357"/>
  <GenH>
    <cos>
      <sub>
        <mul>
          <add>
            <const value="1.2757914192948983"/>
            <segment_ID/>
          </add>
          <mul>
            <Pi/>
            <const value="0.8012161129732946"/>
          </mul>
        </mul>
        <add>
          <mul>
            <const value="1.521230920679684"/>
            <Pi/>
          </mul>
          <div>
            <time/>
            <const value="1.9719238317299592"/>
          </div>
        </add>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <sub>
      <sin>
        <div>
          <cos>
            <time/>
          </cos>
          <mul>
            <const value="0.7158301811818555"/>
            <const value="0.39026591712321346"/>
          </mul>
        </div>
      </sin>
      <mul>
        <div>
          <cos>
            <div>
              <mul>
                <Pi/>
                <const value="0.3512826246653913"/>
              </mul>
              <mul>
                <segment_ID/>
                <sin>
                  <ADF/>
                </sin>
              </mul>
            </div>
          </cos>
          <sub>
            <add>
              <add>
                <add>
                  <sub>
                    <const value="1.3055344756477583"/>
                    <time/>
                  </sub>
                  <add>
                    <const value="1.0012779997174317"/>
                    <const value="1.9209218677997713"/>
                  </add>
                </add>
                <sin>
                  <cos>
                    <add>
                      <const value="1.5862692113906864"/>
                      <const value="1.9948757476672958"/>
                    </add>
                  </cos>
                </sin>
              </add>
              <Pi/>
            </add>
            <mul>
              <Pi/>
              <const value="0.5593923599275894"/>
            </mul>
          </sub>
        </div>
        <cos>
          <mul>
            <time/>
            <const value="0.6366661862506056"/>
          </mul>
        </cos>
      </mul>
    </sub>
  </GenV>
</genome>
