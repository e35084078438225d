<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="2" fitness="46.38185095456639" valid="true" heading_deg="88.35565130161389"/>
  <GenH>
    <mul>
      <sub>
        <sin>
          <segment_ID/>
        </sin>
        <sub>
          <Pi/>
          <const value="1.5047159539278212"/>
        </sub>
      </sub>
      <mul>
        <div>
          <const value="1.1100256442587382"/>
          <const value="0.43387854114350266"/>
        </div>
        <div>
          <segment_ID/>
          <segment_ID/>
        </div>
      </mul>
    </mul>
  </GenH>
  <GenV>
    <sub>
      <time/>
      <time/>
    </sub>
  </GenV>
</genome>
