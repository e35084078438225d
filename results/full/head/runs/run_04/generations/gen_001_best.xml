<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="1" fitness="41.72901042954914" valid="true" heading_deg="88.67594079914674"/>
  <GenH>
    <sub>
      <Pi/>
      <time/>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <mul>
        <sin>
          <Pi/>
        </sin>
        <sub>
          <time/>
          <const value="1.0489918399214977"/>
        </sub>
      </mul>
      <cos>
        <cos>
          <Pi/>
        </cos>
      </cos>
    </mul>
  </GenV>
</genome>
