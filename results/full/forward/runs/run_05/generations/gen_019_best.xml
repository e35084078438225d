<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="19" fitness="49.819078410522366" valid="true" heading_deg="2.3142072989183418"/>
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
    <div>
      <mul>
        <Pi/>
        <const value="0.3512826246653913"/>
      </mul>
      <mul>
        <cos>
          <ADF/>
        </cos>
        <sin>
          <ADF/>
        </sin>
      </mul>
    </div>
  </GenV>
</genome>
