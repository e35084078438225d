<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="15" fitness="101.78675715420995" valid="true" heading_deg="79.76634178795143"/>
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
    <ADF/>
  </GenV>
</genome>
