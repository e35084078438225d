<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="21" fitness="29.502362648039654" valid="true" heading_deg="15.339160834105385"/>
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
    <div>
      <ADF/>
      <div>
        <const value="0.43288625509761625"/>
        <cos>
          <cos>
            <sin>
              <sin>
                <Pi/>
              </sin>
            </sin>
          </cos>
        </cos>
      </div>
    </div>
  </GenV>
</genome>
