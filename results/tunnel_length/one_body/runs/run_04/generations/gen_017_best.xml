<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="17" fitness="16.412053053901964" valid="true" heading_deg="6.203252318744122"/>
  <GenH>
    <div>
      <Pi/>
      <segment_ID/>
    </div>
  </GenH>
  <GenV>
    <sin>
      <sub>
        <time/>
        <sub>
          <const value="1.7382129039755372"/>
          <div>
            <time/>
            <add>
              <Pi/>
              <segment_ID/>
            </add>
          </div>
        </sub>
      </sub>
    </sin>
  </GenV>
</genome>
