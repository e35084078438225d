<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="30" fitness="58.167474155113325" valid="true" heading_deg="2.2326594028441176"/>
  <GenH>
    <cos>
      <sub>
        <const value="1.2757914192948983"/>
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
      </sub>
    </cos>
  </GenH>
  <GenV>
    <mul>
      <div>
        <cos>
          <add>
            <sub>
              <segment_ID/>
              <const value="1.366742574427576"/>
            </sub>
            <sin>
              <segment_ID/>
            </sin>
          </add>
        </cos>
        <sub>
          <add>
            <add>
              <mul>
                <const value="0.7158301811818555"/>
                <const value="0.39026591712321346"/>
              </mul>
              <sin>
                <cos>
                  <div>
                    <cos>
                      <mul>
                        <segment_ID/>
                        <const value="0.3512826246653913"/>
                      </mul>
                    </cos>
                    <mul>
                      <const value="0.7158301811818555"/>
                      <const value="0.39026591712321346"/>
                    </mul>
                  </div>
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
        <div>
          <add>
            <sub>
              <segment_ID/>
              <const value="1.366742574427576"/>
            </sub>
            <sin>
              <segment_ID/>
            </sin>
          </add>
          <mul>
            <const value="0.4776214732757451"/>
            <Pi/>
          </mul>
        </div>
      </cos>
    </mul>
  </GenV>
</genome>
