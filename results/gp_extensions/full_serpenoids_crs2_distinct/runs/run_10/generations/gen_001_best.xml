<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="1" fitness="184.31047401750132" valid="true" heading_deg="75.39119870634907"/>
  <GenH>
    <mul>
      <const value="0.529100399208111"/>
      <sin>
        <add>
          <mul>
            <const value="1.2858076236838292"/>
            <time/>
          </mul>
          <mul>
            <const value="2"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4990373835962503"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.2858076236838292"/>
              <time/>
            </mul>
            <mul>
              <const value="2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="1.4437928381671012"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
