<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="17" fitness="63.52314837801943" valid="true" heading_deg="89.99995277765247"/>
  <GenH>
    <mul>
      <cos>
        <div>
          <const value="1.8277735479511095"/>
          <Pi/>
        </div>
      </cos>
      <cos>
        <div>
          <Pi/>
          <const value="1.0891061484244695"/>
        </div>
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
