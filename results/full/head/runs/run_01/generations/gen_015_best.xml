<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="15" fitness="60.720968616407085" valid="true" heading_deg="89.99992773806973"/>
  <GenH>
    <mul>
      <cos>
        <div>
          <const value="1.8277735479511095"/>
          <Pi/>
        </div>
      </cos>
      <cos>
        <Pi/>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <sub>
        <segment_ID/>
        <segment_ID/>
      </sub>
    </sin>
  </GenV>
</genome>
