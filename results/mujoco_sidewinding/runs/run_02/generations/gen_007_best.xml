<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="7" fitness="13.668773599883673" valid="true" heading_deg="87.90263935977035"/>
  <GenH>
    <mul>
      <mul>
        <add>
          <time/>
          <const value="0.8774176235635964"/>
        </add>
        <cos>
          <Pi/>
        </cos>
      </mul>
      <sin>
        <div>
          <time/>
          <Pi/>
        </div>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
