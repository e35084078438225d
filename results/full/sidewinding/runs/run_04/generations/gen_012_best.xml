<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="12" fitness="43.02912196336508" valid="true" heading_deg="85.71336830479717"/>
  <GenH>
    <sin>
      <div>
        <div>
          <sin>
            <add>
              <segment_ID/>
              <time/>
            </add>
          </sin>
          <mul>
            <div>
              <segment_ID/>
              <const value="1.308286996228072"/>
            </div>
            <cos>
              <cos>
                <cos>
                  <time/>
                </cos>
              </cos>
            </cos>
          </mul>
        </div>
        <sub>
          <Pi/>
          <cos>
            <add>
              <Pi/>
              <time/>
            </add>
          </cos>
        </sub>
      </div>
    </sin>
  </GenH>
  <GenV>
    <sub>
      <ADF/>
      <const value="0.0043247380495805565"/>
    </sub>
  </GenV>
</genome>
