<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="5" fitness="64.97018649882166" valid="true" heading_deg="0.03734834611387404"/>
  <GenH>
    <sin>
      <add>
        <time/>
        <segment_ID/>
      </add>
    </sin>
  </GenH>
  <GenV>
    <mul>
      <div>
        <const value="1.2113940184437495"/>
        <ADF/>
      </div>
      <div>
        <time/>
        <cos>
          <const value="0.9034997673097607"/>
        </cos>
      </div>
    </mul>
  </GenV>
</genome>
