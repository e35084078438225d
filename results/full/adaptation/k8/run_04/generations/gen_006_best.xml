<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="6" fitness="17.340410345436656" valid="true" heading_deg="63.88583776852747"/>
  <GenH>
    <cos>
      <cos>
        <sin>
          <sub>
            <segment_ID/>
            <const value="1.9057850599972965"/>
          </sub>
        </sin>
      </cos>
    </cos>
  </GenH>
  <GenV>
    <div>
      <segment_ID/>
      <sin>
        <add>
          <add>
            <time/>
            <Pi/>
          </add>
          <segment_ID/>
        </add>
      </sin>
    </div>
  </GenV>
</genome>
