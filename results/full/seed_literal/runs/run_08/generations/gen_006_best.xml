<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="6" fitness="81.60005644662655" valid="true" heading_deg="23.787745840979866"/>
  <GenH>
    <sin>
      <add>
        <add>
          <segment_ID/>
          <add>
            <add>
              <time/>
              <segment_ID/>
            </add>
            <sin>
              <const value="1.248173022682273"/>
            </sin>
          </add>
        </add>
        <Pi/>
      </add>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <ADF/>
    </sin>
  </GenV>
</genome>
