<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="27" fitness="34.4680718313307" valid="true" heading_deg="1.7939623452868378"/>
  <GenH>
    <sin>
      <sub>
        <div>
          <Pi/>
          <add>
            <segment_ID/>
            <segment_ID/>
          </add>
        </div>
        <cos>
          <sub>
            <add>
              <segment_ID/>
              <segment_ID/>
            </add>
            <time/>
          </sub>
        </cos>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <add>
      <sin>
        <const value="0.32715355518419487"/>
      </sin>
      <mul>
        <ADF/>
        <add>
          <const value="1.667564697773246"/>
          <cos>
            <time/>
          </cos>
        </add>
      </mul>
    </add>
  </GenV>
</genome>
