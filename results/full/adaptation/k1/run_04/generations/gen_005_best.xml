<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="5" fitness="12.143124562448508" valid="true" heading_deg="52.12361724243582"/>
  <GenH>
    <sin>
      <add>
        <sub>
          <sin>
            <add>
              <segment_ID/>
              <time/>
            </add>
          </sin>
          <cos>
            <segment_ID/>
          </cos>
        </sub>
        <div>
          <Pi/>
          <const value="1.560690164055078"/>
        </div>
      </add>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <cos>
        <add>
          <sin>
            <sub>
              <time/>
              <time/>
            </sub>
          </sin>
          <div>
            <mul>
              <Pi/>
              <const value="0.8308289420598345"/>
            </mul>
            <add>
              <time/>
              <const value="0.9976178790111316"/>
            </add>
          </div>
        </add>
      </cos>
    </cos>
  </GenV>
</genome>
