<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="13" fitness="16.590092724068935" valid="true" heading_deg="3.3432020791731234"/>
  <GenH>
    <div>
      <Pi/>
      <segment_ID/>
    </div>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <sub>
          <const value="0.721452838748905"/>
          <Pi/>
        </sub>
        <sub>
          <segment_ID/>
          <time/>
        </sub>
      </mul>
    </sin>
  </GenV>
</genome>
