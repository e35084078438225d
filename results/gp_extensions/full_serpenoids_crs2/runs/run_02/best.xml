<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="139.92478509775955" valid="true" heading_deg="75.49358102383783"/>
  <GenH>
    <mul>
      <const value="0.5952169042081831"/>
      <sin>
        <add>
          <mul>
            <const value="0.6972419533570281"/>
            <time/>
          </mul>
          <mul>
            <const value="1.761745924946653"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.44111836427030543"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.7001657669707515"/>
              <time/>
            </mul>
            <mul>
              <const value="1.7682402858533854"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.48816786275994173"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
