<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="4" fitness="79.95919649369624" valid="true" heading_deg="17.131634086334504"/>
  <GenH>
    <sin>
      <sub>
        <add>
          <Pi/>
          <add>
            <const value="1.4837144160280564"/>
            <const value="1.84289535024854"/>
          </add>
        </add>
        <sub>
          <time/>
          <segment_ID/>
        </sub>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <sin>
          <ADF/>
        </sin>
        <cos>
          <ADF/>
        </cos>
      </mul>
    </sin>
  </GenV>
</genome>
