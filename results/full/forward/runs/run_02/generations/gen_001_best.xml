<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="1" fitness="5.770796208766342" valid="true" heading_deg="20.40829374358486"/>
  <GenH>
    <add>
      <add>
        <time/>
        <sin>
          <cos>
            <time/>
          </cos>
        </sin>
      </add>
      <add>
        <mul>
          <add>
            <Pi/>
            <const value="1.8520496492593763"/>
          </add>
          <mul>
            <Pi/>
            <segment_ID/>
          </mul>
        </mul>
        <sin>
          <sin>
            <Pi/>
          </sin>
        </sin>
      </add>
    </add>
  </GenH>
  <GenV>
    <cos>
      <ADF/>
    </cos>
  </GenV>
</genome>
