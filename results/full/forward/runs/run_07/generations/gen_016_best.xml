<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="16" fitness="28.72701281881424" valid="true" heading_deg="12.167247653195899"/>
  <GenH>
    <div>
      <cos>
        <add>
          <time/>
          <segment_ID/>
        </add>
      </cos>
      <mul>
        <segment_ID/>
        <const value="0.7359573360505591"/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <sin>
      <div>
        <div>
          <cos>
            <sin>
              <div>
                <time/>
                <time/>
              </div>
            </sin>
          </cos>
          <cos>
            <div>
              <time/>
              <const value="0.5133959771844328"/>
            </div>
          </cos>
        </div>
        <div>
          <const value="0.43288625509761625"/>
          <const value="0.0655987724584084"/>
        </div>
      </div>
    </sin>
  </GenV>
</genome>
