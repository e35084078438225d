<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="8" fitness="9.543349576397901" valid="true" heading_deg="44.61083181344099"/>
  <GenH>
    <sub>
      <mul>
        <mul>
          <const value="0.10527315118123037"/>
          <const value="1.9163940794186094"/>
        </mul>
        <add>
          <mul>
            <sin>
              <segment_ID/>
            </sin>
            <add>
              <segment_ID/>
              <cos>
                <const value="1.9506878936069318"/>
              </cos>
            </add>
          </mul>
          <const value="1.8949635803532703"/>
        </add>
      </mul>
      <mul>
        <sin>
          <const value="1.2408747866968277"/>
        </sin>
        <cos>
          <time/>
        </cos>
      </mul>
    </sub>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <add>
          <Pi/>
          <ADF/>
        </add>
        <mul>
          <mul>
            <Pi/>
            <ADF/>
          </mul>
          <const value="0.8487533624464072"/>
        </mul>
      </sub>
    </cos>
  </GenV>
</genome>
