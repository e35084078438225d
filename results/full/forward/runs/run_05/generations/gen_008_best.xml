<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="8" fitness="41.687820459590135" valid="true" heading_deg="1.1545986659971033"/>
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
        <add>
          <mul>
            <const value="1.521230920679684"/>
            <Pi/>
          </mul>
          <div>
            <time/>
            <const value="1.9719238317299592"/>
          </div>
        </add>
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
        <cos>
          <sin>
            <mul>
              <const value="1.7786993547383751"/>
              <add>
                <Pi/>
                <time/>
              </add>
            </mul>
          </sin>
        </cos>
        <cos>
          <mul>
            <time/>
            <const value="0.6366661862506056"/>
          </mul>
        </cos>
      </mul>
    </sub>
  </GenV>
</genome>
