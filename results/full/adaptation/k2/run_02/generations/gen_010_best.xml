<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="10" fitness="18.63959109060831" valid="true" heading_deg="5.398506484806187"/>
  <GenH>
    <sub>
      <sin>
        <cos>
          <sin>
            <time/>
          </sin>
        </cos>
      </sin>
      <sin>
        <div>
          <div>
            <segment_ID/>
            <time/>
          </div>
          <sin>
            <div>
              <time/>
              <const value="0.7828911398938814"/>
            </div>
          </sin>
        </div>
      </sin>
    </sub>
  </GenH>
  <GenV>
    <sin>
      <add>
        <sub>
          <add>
            <mul>
              <const value="1.6015178040595588"/>
              <const value="1.1413111149209172"/>
            </mul>
            <sub>
              <segment_ID/>
              <const value="1.541036389834451"/>
            </sub>
          </add>
          <add>
            <Pi/>
            <sub>
              <add>
                <div>
                  <sub>
                    <Pi/>
                    <const value="1.927215216101064"/>
                  </sub>
                  <cos>
                    <const value="0.4719736235299261"/>
                  </cos>
                </div>
                <cos>
                  <add>
                    <const value="0.5918109412361163"/>
                    <const value="1.4391261899477956"/>
                  </add>
                </cos>
              </add>
              <sub>
                <segment_ID/>
                <const value="1.685687504085013"/>
              </sub>
            </sub>
          </add>
        </sub>
        <div>
          <time/>
          <Pi/>
        </div>
      </add>
    </sin>
  </GenV>
</genome>
