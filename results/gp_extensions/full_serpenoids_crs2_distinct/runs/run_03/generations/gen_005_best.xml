<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="5" fitness="153.7866113512052" valid="true" heading_deg="80.4319379233992"/>
  <GenH>
    <mul>
      <const value="0.3391915763472159"/>
      <sin>
        <add>
          <mul>
            <const value="1.3533538772864357"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.5729521110901803"/>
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
      <const value="0.4857126260939415"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.3533538772864357"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.5729521110901803"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="1.464201643278929"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
