<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="25" fitness="20.697730771404665" valid="true" heading_deg="78.5744055426013"/>
  <GenH>
    <cos>
      <div>
        <div>
          <sin>
            <div>
              <const value="0.9066955057817834"/>
              <Pi/>
            </div>
          </sin>
          <mul>
            <sin>
              <div>
                <const value="0.9066955057817834"/>
                <Pi/>
              </div>
            </sin>
            <sin>
              <segment_ID/>
            </sin>
          </mul>
        </div>
        <sub>
          <sin>
            <time/>
          </sin>
          <sub>
            <Pi/>
            <Pi/>
          </sub>
        </sub>
      </div>
    </cos>
  </GenH>
  <GenV>
    <div>
      <div>
        <cos>
          <const value="1.1264282727876354"/>
        </cos>
        <const value="0.7502183604323605"/>
      </div>
      <ADF/>
    </div>
  </GenV>
</genome>
