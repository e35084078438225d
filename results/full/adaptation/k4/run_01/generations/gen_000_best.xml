<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="0" fitness="7.301808742302693" valid="true" heading_deg="11.467583916837834"/>
  <GenH>
    <mul>
      <div>
        <mul>
          <sub>
            <time/>
            <Pi/>
          </sub>
          <segment_ID/>
        </mul>
        <add>
          <add>
            <Pi/>
            <const value="1.8624983054045103"/>
          </add>
          <const value="0.9680421666798578"/>
        </add>
      </div>
      <sin>
        <mul>
          <mul>
            <segment_ID/>
            <segment_ID/>
          </mul>
          <cos>
            <segment_ID/>
          </cos>
        </mul>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <Pi/>
      <sin>
        <add>
          <ADF/>
          <segment_ID/>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
