<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="5" fitness="62.028397592494294" valid="true" heading_deg="86.98323392608432"/>
  <GenH>
    <sin>
      <cos>
        <sub>
          <cos>
            <sub>
              <sin>
                <time/>
              </sin>
              <sin>
                <Pi/>
              </sin>
            </sub>
          </cos>
          <add>
            <Pi/>
            <time/>
          </add>
        </sub>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <add>
        <sin>
          <const value="1.7226817228885976"/>
        </sin>
        <time/>
      </add>
    </cos>
  </GenV>
</genome>
