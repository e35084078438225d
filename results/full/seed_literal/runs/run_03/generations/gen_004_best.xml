<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="4" fitness="53.509691671144225" valid="true" heading_deg="83.76417697175629"/>
  <GenH>
    <sin>
      <time/>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <add>
        <cos>
          <cos>
            <mul>
              <Pi/>
              <mul>
                <const value="1.511519074545197"/>
                <const value="0.38874757484603806"/>
              </mul>
            </mul>
          </cos>
        </cos>
        <time/>
      </add>
    </sin>
  </GenV>
</genome>
