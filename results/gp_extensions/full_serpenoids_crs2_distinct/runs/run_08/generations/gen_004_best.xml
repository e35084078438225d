<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="4" fitness="179.63525952057464" valid="true" heading_deg="74.5400078392983"/>
  <GenH>
    <mul>
      <const value="0.6608751590473793"/>
      <sin>
        <add>
          <mul>
            <const value="1.1163836856074059"/>
            <time/>
          </mul>
          <mul>
            <const value="2"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.5051092057416307"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.1163836856074059"/>
              <time/>
            </mul>
            <mul>
              <const value="2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="1.4831471829206087"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
