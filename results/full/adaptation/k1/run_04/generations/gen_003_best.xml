<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="3" fitness="10.138938238713198" valid="true" heading_deg="85.09286294026299"/>
  <GenH>
    <mul>
      <sub>
        <cos>
          <sin>
            <time/>
          </sin>
        </cos>
        <sin>
          <const value="0.9773778130106716"/>
        </sin>
      </sub>
      <div>
        <time/>
        <Pi/>
      </div>
    </mul>
  </GenH>
  <GenV>
    <div>
      <ADF/>
      <time/>
    </div>
  </GenV>
</genome>
