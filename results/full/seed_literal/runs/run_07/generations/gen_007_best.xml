<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="7" fitness="63.139896276526834" valid="true" heading_deg="86.84959043765032"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <sub>
        <div>
          <cos>
            <segment_ID/>
          </cos>
          <mul>
            <Pi/>
            <const value="1.7659554441507948"/>
          </mul>
        </div>
        <mul>
          <sin>
            <segment_ID/>
          </sin>
          <cos>
            <Pi/>
          </cos>
        </mul>
      </sub>
    </div>
  </GenH>
  <GenV>
    <div>
      <ADF/>
      <Pi/>
    </div>
  </GenV>
</genome>
