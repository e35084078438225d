<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="13" fitness="68.31478336663416" valid="true" heading_deg="45.24037831964666"/>
  <GenH>
    <sub>
      <Pi/>
      <time/>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <Pi/>
      </sin>
      <cos>
        <div>
          <mul>
            <Pi/>
            <const value="0.5912995088304938"/>
          </mul>
          <div>
            <time/>
            <ADF/>
          </div>
        </div>
      </cos>
    </mul>
  </GenV>
</genome>
