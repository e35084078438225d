<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="13" fitness="186.87569570393256" valid="true" heading_deg="72.37242708610307"/>
  <GenH>
    <mul>
      <const value="0.6423119141010105"/>
      <sin>
        <add>
          <mul>
            <const value="1.301367216633053"/>
            <time/>
          </mul>
          <mul>
            <const value="1.9360923975064985"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.47742086120051264"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.301367216633053"/>
              <time/>
            </mul>
            <mul>
              <const value="1.9360923975064985"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.46245229631047596"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
