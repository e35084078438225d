<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="21" fitness="182.08430127012878" valid="true" heading_deg="79.40704854017211"/>
  <GenH>
    <mul>
      <const value="0.5831766779340285"/>
      <sin>
        <add>
          <mul>
            <const value="0.98619628665459"/>
            <time/>
          </mul>
          <mul>
            <const value="1.8632586217120413"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.46639343034848607"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.98619628665459"/>
              <time/>
            </mul>
            <mul>
              <const value="1.8632586217120413"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.5044472065916951"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
