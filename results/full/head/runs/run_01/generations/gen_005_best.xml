<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="5" fitness="46.38185095456639" valid="true" heading_deg="88.35565130161389"/>
  <GenH>
    <mul>
      <div>
        <Pi/>
        <const value="1.0891061484244695"/>
      </div>
      <cos>
        <Pi/>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <sub>
        <ADF/>
        <ADF/>
      </sub>
    </sin>
  </GenV>
</genome>
