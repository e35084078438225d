<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="26" fitness="21.409811499855795" valid="true" heading_deg="11.262416157074979"/>
  <GenH>
    <div>
      <div>
        <Pi/>
        <segment_ID/>
      </div>
      <sub>
        <const value="0.2083885191243089"/>
        <const value="1.4735401799131764"/>
      </sub>
    </div>
  </GenH>
  <GenV>
    <sin>
      <sub>
        <time/>
        <sub>
          <const value="1.7382129039755372"/>
          <div>
            <time/>
            <sub>
              <div>
                <time/>
                <sub>
                  <add>
                    <Pi/>
                    <segment_ID/>
                  </add>
                  <Pi/>
                </sub>
              </div>
              <Pi/>
            </sub>
          </div>
        </sub>
      </sub>
    </sin>
  </GenV>
</genome>
