<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="0" fitness="7.980975951102905" valid="true" heading_deg="81.8731845285417"/>
  <GenH>
    <sin>
      <sin>
        <add>
          <cos>
            <Pi/>
          </cos>
          <sin>
            <const value="0.48736951416430285"/>
          </sin>
        </add>
      </sin>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <div>
        <div>
          <mul>
            <ADF/>
            <time/>
          </mul>
          <sin>
            <const value="0.45280393977079925"/>
          </sin>
        </div>
        <add>
          <div>
            <segment_ID/>
            <time/>
          </div>
          <sin>
            <ADF/>
          </sin>
        </add>
      </div>
      <sin>
        <sin>
          <sub>
            <time/>
            <const value="0.3422571800907652"/>
          </sub>
        </sin>
      </sin>
    </mul>
  </GenV>
</genome>
