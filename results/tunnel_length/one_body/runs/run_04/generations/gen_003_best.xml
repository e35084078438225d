<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="3" fitness="9.007339452703865" valid="true" heading_deg="1.792511600931724"/>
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
          <cos>
            <cos>
              <sin>
                <sin>
                  <cos>
                    <const value="0.2140023905525006"/>
                  </cos>
                </sin>
              </sin>
            </cos>
          </cos>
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
              <add>
                <Pi/>
                <segment_ID/>
              </add>
              <Pi/>
            </sub>
          </div>
        </sub>
      </sub>
    </sin>
  </GenV>
</genome>
