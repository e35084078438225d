<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="0" fitness="9.256969344276415" valid="true" heading_deg="9.032427736730485"/>
  <GenH>
    <sin>
      <mul>
        <sub>
          <time/>
          <Pi/>
        </sub>
        <div>
          <const value="0.08017256674007256"/>
          <segment_ID/>
        </div>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <sin>
          <ADF/>
        </sin>
      </sin>
      <mul>
        <mul>
          <Pi/>
          <time/>
        </mul>
        <div>
          <const value="0.43288625509761625"/>
          <const value="0.0655987724584084"/>
        </div>
      </mul>
    </mul>
  </GenV>
</genome>
