<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="24" fitness="16.001289860357954" valid="true" heading_deg="4.328262018102677"/>
  <GenH>
    <sin>
      <mul>
        <sub>
          <add>
            <sub>
              <sub>
                <const value="0.21543101901625117"/>
                <time/>
              </sub>
              <div>
                <segment_ID/>
                <time/>
              </div>
            </sub>
            <time/>
          </add>
          <segment_ID/>
        </sub>
        <cos>
          <sub>
            <time/>
            <sub>
              <Pi/>
              <segment_ID/>
            </sub>
          </sub>
        </cos>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <add>
      <cos>
        <Pi/>
      </cos>
      <sin>
        <sub>
          <Pi/>
          <const value="1.0529528205370726"/>
        </sub>
      </sin>
    </add>
  </GenV>
</genome>
