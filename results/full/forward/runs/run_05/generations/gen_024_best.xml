<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="24" fitness="54.59305440097284" valid="true" heading_deg="11.11292469117343"/>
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
        <sub>
          <const value="0.503426770670746"/>
          <time/>
        </sub>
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
            <sub>
              <add>
                <add>
                  <add>
                    <sub>
                      <const value="1.3055344756477583"/>
                      <time/>
                    </sub>
                    <div>
                      <add>
                        <cos>
                          <time/>
                        </cos>
                        <sin>
                          <segment_ID/>
                        </sin>
                      </add>
                      <mul>
                        <cos>
                          <ADF/>
                        </cos>
                        <sin>
                          <ADF/>
                        </sin>
                      </mul>
                    </div>
                  </add>
                  <cos>
                    <Pi/>
                  </cos>
                </add>
                <Pi/>
              </add>
              <mul>
                <Pi/>
                <const value="0.5593923599275894"/>
              </mul>
            </sub>
          </cos>
          <sub>
            <add>
              <mul>
                <time/>
                <const value="0.6366661862506056"/>
              </mul>
              <Pi/>
            </add>
            <mul>
              <Pi/>
              <const value="0.5593923599275894"/>
            </mul>
          </sub>
        </div>
        <const value="1.0012779997174317"/>
      </mul>
    </sub>
  </GenV>
</genome>
