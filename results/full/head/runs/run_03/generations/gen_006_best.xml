<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="6" fitness="46.38185095456639" valid="true" heading_deg="88.35565130161389"/>
  <GenH>
    <sub>
      <sin>
        <cos>
          <Pi/>
        </cos>
      </sin>
      <div>
        <const value="0.8725693332584152"/>
        <segment_ID/>
      </div>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <add>
        <add>
          <ADF/>
          <ADF/>
        </add>
        <mul>
          <time/>
          <const value="1.841986635626239"/>
        </mul>
      </add>
      <sub>
        <mul>
          <ADF/>
          <ADF/>
        </mul>
        <mul>
          <ADF/>
          <ADF/>
        </mul>
      </sub>
    </mul>
  </GenV>
</genome>
