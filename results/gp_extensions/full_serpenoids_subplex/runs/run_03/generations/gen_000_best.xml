<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="0" fitness="138.60580476489883" valid="true" heading_deg="68.31330976222898"/>
  <GenH>
    <mul>
      <const value="0.564372971689965"/>
      <sin>
        <add>
          <mul>
            <const value="1.0889059648472919"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.7236527682165614"/>
              <Pi/>
            </mul>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4672986584829366"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.0826559648472918"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.7236527682165614"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.5833639512063302"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
