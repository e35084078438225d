<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="5" fitness="11.93368993546959" valid="true" heading_deg="41.482872676582716"/>
  <GenH>
    <add>
      <segment_ID/>
      <div>
        <sin>
          <Pi/>
        </sin>
        <div>
          <const value="1.780250104436812"/>
          <time/>
        </div>
      </div>
    </add>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
