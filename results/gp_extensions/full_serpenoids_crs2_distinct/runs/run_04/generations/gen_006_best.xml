<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="6" fitness="180.53650878333943" valid="true" heading_deg="79.22844478129723"/>
  <GenH>
    <mul>
      <const value="0.5003249884958287"/>
      <sin>
        <add>
          <mul>
            <const value="0.9185353358970796"/>
            <time/>
          </mul>
          <mul>
            <const value="1.8315158332439876"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4297792906250975"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.9185353358970796"/>
              <time/>
            </mul>
            <mul>
              <const value="1.8315158332439876"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.43829763312538733"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
