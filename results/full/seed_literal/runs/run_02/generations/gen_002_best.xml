<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="2" fitness="52.05549656772005" valid="true" heading_deg="86.15997003323874"/>
  <GenH>
    <mul>
      <cos>
        <mul>
          <div>
            <mul>
              <const value="1.7961827633202925"/>
              <segment_ID/>
            </mul>
            <sin>
              <Pi/>
            </sin>
          </div>
          <time/>
        </mul>
      </cos>
      <div>
        <segment_ID/>
        <sin>
          <const value="1.5611746334493914"/>
        </sin>
      </div>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
