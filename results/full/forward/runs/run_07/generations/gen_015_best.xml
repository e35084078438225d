<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="15" fitness="28.468757053274825" valid="true" heading_deg="16.685814675579184"/>
  <GenH>
    <cos>
      <div>
        <sin>
          <sin>
            <div>
              <sin>
                <add>
                  <time/>
                  <segment_ID/>
                </add>
              </sin>
              <sin>
                <add>
                  <time/>
                  <segment_ID/>
                </add>
              </sin>
            </div>
          </sin>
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
          <const value="0.43288625509761625"/>
          <const value="0.0655987724584084"/>
        </div>
      </cos>
      <div>
        <const value="0.43288625509761625"/>
        <const value="0.0655987724584084"/>
      </div>
    </div>
  </GenV>
</genome>
