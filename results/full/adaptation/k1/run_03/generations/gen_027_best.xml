<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="27" fitness="29.570339802180737" valid="true" heading_deg="86.39022646790193"/>
  <GenH>
    <div>
      <add>
        <div>
          <mul>
            <sub>
              <time/>
              <time/>
            </sub>
            <const value="0.5382597097556456"/>
          </mul>
          <cos>
            <const value="1.7219489244306108"/>
          </cos>
        </div>
        <div>
          <mul>
            <Pi/>
            <segment_ID/>
          </mul>
          <sub>
            <Pi/>
            <const value="1.871544727449666"/>
          </sub>
        </div>
      </add>
      <div>
        <mul>
          <mul>
            <segment_ID/>
            <Pi/>
          </mul>
          <sin>
            <time/>
          </sin>
        </mul>
        <cos>
          <time/>
        </cos>
      </div>
    </div>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
