<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="1" fitness="46.38185095456639" valid="true" heading_deg="88.35565130161389"/>
  <GenH>
    <mul>
      <Pi/>
      <sin>
        <sub>
          <sin>
            <const value="1.40599692914404"/>
          </sin>
          <Pi/>
        </sub>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <sub>
      <ADF/>
      <ADF/>
    </sub>
  </GenV>
</genome>
