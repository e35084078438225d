<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="4" fitness="50.768901127208274" valid="true" heading_deg="3.3889150450323138"/>
  <GenH>
    <sub>
      <sin>
        <add>
          <time/>
          <segment_ID/>
        </add>
      </sin>
      <div>
        <const value="1.9371422812233907"/>
        <time/>
      </div>
    </sub>
  </GenH>
  <GenV>
    <div>
      <sub>
        <ADF/>
        <ADF/>
      </sub>
      <const value="1.33033048228015"/>
    </div>
  </GenV>
</genome>
