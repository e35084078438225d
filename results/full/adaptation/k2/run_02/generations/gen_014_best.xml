<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="14" fitness="27.222247555908996" valid="true" heading_deg="0.8087269238182552"/>
  <GenH>
    <cos>
      <cos>
        <add>
          <sin>
            <add>
              <time/>
              <Pi/>
            </add>
          </sin>
          <mul>
            <cos>
              <mul>
                <const value="0.025662363633500718"/>
                <time/>
              </mul>
            </cos>
            <add>
              <const value="0.3092001059769838"/>
              <Pi/>
            </add>
          </mul>
        </add>
      </cos>
    </cos>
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
