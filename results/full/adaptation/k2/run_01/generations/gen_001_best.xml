<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="1" fitness="20.252439024044225" valid="true" heading_deg="2.4008089643191224"/>
  <GenH>
    <cos>
      <div>
        <Pi/>
        <segment_ID/>
      </div>
    </cos>
  </GenH>
  <GenV>
    <div>
      <cos>
        <time/>
      </cos>
      <sub>
        <mul>
          <const value="1.200607253687936"/>
          <Pi/>
        </mul>
        <Pi/>
      </sub>
    </div>
  </GenV>
</genome>
