<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="18" fitness="49.9393980683289" valid="true" heading_deg="87.32896028495001"/>
  <GenH>
    <cos>
      <sub>
        <sin>
          <const value="0.32893207135690194"/>
        </sin>
        <time/>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <div>
      <sin>
        <time/>
      </sin>
      <div>
        <Pi/>
        <Pi/>
      </div>
    </div>
  </GenV>
</genome>
