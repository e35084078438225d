<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="8" fitness="13.565751730779747" valid="true" heading_deg="82.39858209483907"/>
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
    <cos>
      <ADF/>
    </cos>
  </GenV>
</genome>
