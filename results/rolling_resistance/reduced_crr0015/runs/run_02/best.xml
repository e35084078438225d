<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="10" fitness="14.186755919981849" valid="true" heading_deg="85.9576725428991"/>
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
    <sin>
      <cos>
        <ADF/>
      </cos>
    </sin>
  </GenV>
</genome>
