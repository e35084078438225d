<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="1" fitness="4.725245525260534" valid="true" heading_deg="55.55545434762285"/>
  <GenH>
    <cos>
      <div>
        <time/>
        <const value="0.6800544665820438"/>
      </div>
    </cos>
  </GenH>
  <GenV>
    <sub>
      <sin>
        <ADF/>
      </sin>
      <div>
        <const value="0.9160819259291286"/>
        <time/>
      </div>
    </sub>
  </GenV>
</genome>
