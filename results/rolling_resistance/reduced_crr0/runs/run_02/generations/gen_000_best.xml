<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="10.27402361839046" valid="true" heading_deg="73.08715000934434"/>
  <GenH>
    <add>
      <mul>
        <cos>
          <Pi/>
        </cos>
        <cos>
          <const value="0.38254809290763947"/>
        </cos>
      </mul>
      <div>
        <sin>
          <Pi/>
        </sin>
        <div>
          <const value="1.780250104436812"/>
          <time/>
        </div>
      </div>
    </add>
  </GenH>
  <GenV>
    <add>
      <div>
        <sin>
          <const value="0.7483071243962716"/>
        </sin>
        <sub>
          <const value="1.1964265480767686"/>
          <ADF/>
        </sub>
      </div>
      <mul>
        <add>
          <segment_ID/>
          <segment_ID/>
        </add>
        <sin>
          <time/>
        </sin>
      </mul>
    </add>
  </GenV>
</genome>
