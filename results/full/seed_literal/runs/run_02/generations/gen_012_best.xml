<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="12" fitness="85.27400314159651" valid="true" heading_deg="17.82979904928947"/>
  <GenH>
    <sin>
      <mul>
        <const value="1.7303680949966382"/>
        <div>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
          <cos>
            <const value="0.041067754258234945"/>
          </cos>
        </div>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <ADF/>
    </sin>
  </GenV>
</genome>
