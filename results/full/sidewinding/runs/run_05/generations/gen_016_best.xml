<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="16" fitness="39.07753895487055" valid="true" heading_deg="87.31081811046104"/>
  <GenH>
    <add>
      <sin>
        <add>
          <const value="0.13764034476632014"/>
          <Pi/>
        </add>
      </sin>
      <cos>
        <time/>
      </cos>
    </add>
  </GenH>
  <GenV>
    <mul>
      <cos>
        <sub>
          <const value="1.3055344756477583"/>
          <time/>
        </sub>
      </cos>
      <sin>
        <mul>
          <Pi/>
          <const value="0.7696407123735702"/>
        </mul>
      </sin>
    </mul>
  </GenV>
</genome>
