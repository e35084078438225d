<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="3" fitness="10.638535592173744" valid="true" heading_deg="87.1387323697535"/>
  <GenH>
    <mul>
      <div>
        <mul>
          <cos>
            <Pi/>
          </cos>
          <sub>
            <Pi/>
            <segment_ID/>
          </sub>
        </mul>
        <div>
          <sub>
            <time/>
            <const value="0.11295129263087156"/>
          </sub>
          <sub>
            <Pi/>
            <segment_ID/>
          </sub>
        </div>
      </div>
      <cos>
        <mul>
          <add>
            <time/>
            <const value="0.8774176235635964"/>
          </add>
          <cos>
            <Pi/>
          </cos>
        </mul>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <sub>
      <sub>
        <ADF/>
        <Pi/>
      </sub>
      <const value="1.2775170405694471"/>
    </sub>
  </GenV>
</genome>
