<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="8" fitness="20.834616154275125" valid="true" heading_deg="12.688233341205466"/>
  <GenH>
    <sub>
      <sub>
        <mul>
          <Pi/>
          <segment_ID/>
        </mul>
        <div>
          <sub>
            <time/>
            <time/>
          </sub>
          <sub>
            <time/>
            <const value="1.7554135787880618"/>
          </sub>
        </div>
      </sub>
      <cos>
        <time/>
      </cos>
    </sub>
  </GenH>
  <GenV>
    <time/>
  </GenV>
</genome>
