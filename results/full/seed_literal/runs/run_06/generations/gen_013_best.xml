<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="13" fitness="62.56041447924429" valid="true" heading_deg="23.590877533462372"/>
  <GenH>
    <mul>
      <cos>
        <sub>
          <segment_ID/>
          <time/>
        </sub>
      </cos>
      <add>
        <sub>
          <const value="1.981066305048035"/>
          <segment_ID/>
        </sub>
        <mul>
          <segment_ID/>
          <time/>
        </mul>
      </add>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <Pi/>
      <ADF/>
    </mul>
  </GenV>
</genome>
