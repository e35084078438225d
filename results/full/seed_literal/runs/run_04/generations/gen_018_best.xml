<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="18" fitness="105.27123594066546" valid="true" heading_deg="84.9988155074527"/>
  <GenH>
    <sin>
      <sub>
        <sub>
          <sin>
            <cos>
              <add>
                <segment_ID/>
                <time/>
              </add>
            </cos>
          </sin>
          <sub>
            <add>
              <segment_ID/>
              <time/>
            </add>
            <sin>
              <const value="1.0520577274191505"/>
            </sin>
          </sub>
        </sub>
        <add>
          <segment_ID/>
          <time/>
        </add>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <div>
      <mul>
        <sub>
          <const value="1.852817562356433"/>
          <const value="0.990018063323709"/>
        </sub>
        <div>
          <cos>
            <time/>
          </cos>
          <cos>
            <segment_ID/>
          </cos>
        </div>
      </mul>
      <Pi/>
    </div>
  </GenV>
</genome>
