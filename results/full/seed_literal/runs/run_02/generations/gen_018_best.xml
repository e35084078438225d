<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="18" fitness="116.93084349326377" valid="true" heading_deg="6.332900275902798"/>
  <GenH>
    <sin>
      <mul>
        <const value="0.41105371393688706"/>
        <add>
          <add>
            <segment_ID/>
            <sub>
              <div>
                <Pi/>
                <time/>
              </div>
              <const value="1.2206308450130443"/>
            </sub>
          </add>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
        </add>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <Pi/>
      </sin>
      <mul>
        <segment_ID/>
        <time/>
      </mul>
    </mul>
  </GenV>
</genome>
