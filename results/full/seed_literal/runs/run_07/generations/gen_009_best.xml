<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="9" fitness="77.08446093363521" valid="true" heading_deg="49.11106864398921"/>
  <GenH>
    <sin>
      <sub>
        <segment_ID/>
        <time/>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <div>
          <time/>
          <cos>
            <div>
              <const value="1.5794392758000777"/>
              <sub>
                <segment_ID/>
                <time/>
              </sub>
            </div>
          </cos>
        </div>
        <sin>
          <segment_ID/>
        </sin>
      </sub>
    </cos>
  </GenV>
</genome>
