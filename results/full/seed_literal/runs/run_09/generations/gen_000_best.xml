<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="0" fitness="41.351756296460145" valid="true" heading_deg="4.763442736315415"/>
  <GenH>
    <sin>
      <sin>
        <sub>
          <time/>
          <sub>
            <const value="0.8110336908593705"/>
            <segment_ID/>
          </sub>
        </sub>
      </sin>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <mul>
        <div>
          <sub>
            <const value="1.0346138930154405"/>
            <ADF/>
          </sub>
          <sin>
            <time/>
          </sin>
        </div>
        <segment_ID/>
      </mul>
    </cos>
  </GenV>
</genome>
