<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="13" fitness="95.15110252923171" valid="true" heading_deg="51.40490466846978"/>
  <GenH>
    <sin>
      <sin>
        <sub>
          <segment_ID/>
          <add>
            <div>
              <time/>
              <Pi/>
            </div>
            <sin>
              <Pi/>
            </sin>
          </add>
        </sub>
      </sin>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <ADF/>
    </sin>
  </GenV>
</genome>
