<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="16" fitness="184.43086543361872" valid="true" heading_deg="74.074897175981"/>
  <GenH>
    <mul>
      <const value="0.56561910458397"/>
      <sin>
        <add>
          <mul>
            <const value="1.2274297935704606"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.620518803369459"/>
              <Pi/>
            </mul>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4787043745144221"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.2274297935704606"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.620518803369459"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.42648358024931937"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
