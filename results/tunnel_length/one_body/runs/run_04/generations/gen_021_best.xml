<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="21" fitness="20.233613135988573" valid="true" heading_deg="0.5677404358877874"/>
  <GenH>
    <sub>
      <const value="0.7181172849732314"/>
      <mul>
        <div>
          <div>
            <Pi/>
            <sub>
              <const value="0.2083885191243089"/>
              <const value="1.4735401799131764"/>
            </sub>
          </div>
          <sub>
            <sub>
              <const value="0.2083885191243089"/>
              <const value="1.4735401799131764"/>
            </sub>
            <segment_ID/>
          </sub>
        </div>
        <const value="1.909605811959928"/>
      </mul>
    </sub>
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
