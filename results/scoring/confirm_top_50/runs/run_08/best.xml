<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="9" fitness="41.449648290959296" valid="true" heading_deg="88.04049588281887"/>
  <GenH>
    <mul>
      <sub>
        <Pi/>
        <cos>
          <time/>
        </cos>
      </sub>
      <div>
        <cos>
          <time/>
        </cos>
        <mul>
          <const value="1.7379706823126027"/>
          <Pi/>
        </mul>
      </div>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <time/>
      </sin>
    </sin>
  </GenV>
</genome>
