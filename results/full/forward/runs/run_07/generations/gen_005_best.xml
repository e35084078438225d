<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="5" fitness="17.0512651446857" valid="true" heading_deg="7.156510296062962"/>
  <GenH>
    <cos>
      <div>
        <sin>
          <mul>
            <const value="0.14753234027684692"/>
            <time/>
          </mul>
        </sin>
        <sin>
          <add>
            <time/>
            <segment_ID/>
          </add>
        </sin>
      </div>
    </cos>
  </GenH>
  <GenV>
    <div>
      <cos>
        <sin>
          <sin>
            <Pi/>
          </sin>
        </sin>
      </cos>
      <div>
        <const value="0.43288625509761625"/>
        <const value="0.0655987724584084"/>
      </div>
    </div>
  </GenV>
</genome>
