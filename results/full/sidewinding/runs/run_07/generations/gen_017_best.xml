<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="17" fitness="43.551278444812084" valid="true" heading_deg="86.64101284584075"/>
  <GenH>
    <sin>
      <sub>
        <cos>
          <const value="1.577265609643557"/>
        </cos>
        <cos>
          <add>
            <Pi/>
            <time/>
          </add>
        </cos>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <time/>
      </sin>
    </sin>
  </GenV>
</genome>
