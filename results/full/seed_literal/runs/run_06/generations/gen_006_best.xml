<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="6" fitness="51.444211247670616" valid="true" heading_deg="44.294642192038324"/>
  <GenH>
    <cos>
      <sub>
        <mul>
          <add>
            <mul>
              <segment_ID/>
              <const value="0.6576156825764803"/>
            </mul>
            <sub>
              <segment_ID/>
              <time/>
            </sub>
          </add>
          <cos>
            <sub>
              <const value="1.9700690023836585"/>
              <Pi/>
            </sub>
          </cos>
        </mul>
        <sub>
          <segment_ID/>
          <segment_ID/>
        </sub>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <add>
        <sin>
          <const value="0.3641978288359542"/>
        </sin>
        <add>
          <ADF/>
          <ADF/>
        </add>
      </add>
    </cos>
  </GenV>
</genome>
