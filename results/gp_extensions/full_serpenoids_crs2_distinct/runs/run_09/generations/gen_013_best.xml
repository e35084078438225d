<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="13" fitness="185.41273217276682" valid="true" heading_deg="73.10438560794788"/>
  <GenH>
    <mul>
      <const value="0.5851079654584747"/>
      <sin>
        <add>
          <mul>
            <const value="1.3319947125659284"/>
            <time/>
          </mul>
          <mul>
            <const value="2"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.5343765621714457"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.3319947125659284"/>
              <time/>
            </mul>
            <mul>
              <const value="2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.41720520429399055"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
