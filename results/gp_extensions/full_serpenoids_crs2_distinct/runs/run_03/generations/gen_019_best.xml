<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="19" fitness="168.80449306223213" valid="true" heading_deg="77.73594964091073"/>
  <GenH>
    <mul>
      <const value="0.5225933557403398"/>
      <sin>
        <add>
          <mul>
            <const value="1.1495660560423486"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.5203816488573982"/>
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
      <const value="0.45756098319298044"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.1495660560423486"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.5203816488573982"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="1.582653531980726"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
