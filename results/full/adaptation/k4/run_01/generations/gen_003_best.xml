<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="3" fitness="12.048205022175175" valid="true" heading_deg="52.31037708285781"/>
  <GenH>
    <div>
      <cos>
        <div>
          <time/>
          <Pi/>
        </div>
      </cos>
      <div>
        <mul>
          <segment_ID/>
          <const value="0.52326620593773"/>
        </mul>
        <mul>
          <time/>
          <const value="1.811606786732081"/>
        </mul>
      </div>
    </div>
  </GenH>
  <GenV>
    <div>
      <add>
        <sub>
          <Pi/>
          <segment_ID/>
        </sub>
        <sub>
          <const value="1.421155295328673"/>
          <ADF/>
        </sub>
      </add>
      <sub>
        <segment_ID/>
        <sub>
          <sin>
            <sin>
              <segment_ID/>
            </sin>
          </sin>
          <Pi/>
        </sub>
      </sub>
    </div>
  </GenV>
</genome>
