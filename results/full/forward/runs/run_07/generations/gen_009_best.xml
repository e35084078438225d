<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="9" fitness="18.431713370622457" valid="true" heading_deg="13.470069609364844"/>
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
        <div>
          <Pi/>
          <time/>
        </div>
      </cos>
      <div>
        <const value="0.43288625509761625"/>
        <const value="0.0655987724584084"/>
      </div>
    </div>
  </GenV>
</genome>
