<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="13" fitness="23.45248631454795" valid="true" heading_deg="21.0536554126023"/>
  <GenH>
    <cos>
      <div>
        <sin>
          <mul>
            <const value="0.14753234027684692"/>
            <mul>
              <add>
                <Pi/>
                <time/>
              </add>
              <cos>
                <const value="1.3473103837323972"/>
              </cos>
            </mul>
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
          <div>
            <ADF/>
            <time/>
          </div>
        </sin>
      </cos>
      <div>
        <const value="0.43288625509761625"/>
        <const value="0.0655987724584084"/>
      </div>
    </div>
  </GenV>
</genome>
