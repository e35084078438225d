<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="4" fitness="15.189008601107176" valid="true" heading_deg="4.723061001648956"/>
  <GenH>
    <add>
      <div>
        <time/>
        <Pi/>
      </div>
      <div>
        <div>
          <add>
            <cos>
              <time/>
            </cos>
            <time/>
          </add>
          <segment_ID/>
        </div>
        <add>
          <div>
            <time/>
            <Pi/>
          </div>
          <sub>
            <const value="1.8926519396082595"/>
            <const value="1.23468004041014"/>
          </sub>
        </add>
      </div>
    </add>
  </GenH>
  <GenV>
    <mul>
      <Pi/>
      <sin>
        <ADF/>
      </sin>
    </mul>
  </GenV>
</genome>
