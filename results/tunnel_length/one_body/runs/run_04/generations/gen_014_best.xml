<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="14" fitness="11.30220374747995" valid="true" heading_deg="1.678393992412402"/>
  <GenH>
    <sub>
      <const value="0.7181172849732314"/>
      <mul>
        <div>
          <div>
            <Pi/>
            <sub>
              <sub>
                <time/>
                <segment_ID/>
              </sub>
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
