<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="7" fitness="20.49530820422108" valid="true" heading_deg="75.43810990432706"/>
  <GenH>
    <sin>
      <add>
        <mul>
          <add>
            <time/>
            <const value="1.179833091516917"/>
          </add>
          <sub>
            <Pi/>
            <const value="1.90691989013121"/>
          </sub>
        </mul>
        <Pi/>
      </add>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <mul>
          <const value="0.26934002037708127"/>
          <time/>
        </mul>
      </sin>
    </sin>
  </GenV>
</genome>
