<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="0" fitness="174.58734712224623" valid="true" heading_deg="82.21578811519757"/>
  <GenH>
    <mul>
      <const value="0.3729328321537519"/>
      <sin>
        <add>
          <mul>
            <const value="1.1389840927464057"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.5827611547116517"/>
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
      <const value="0.43680181789475814"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.1389840927464057"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.5827611547116517"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.4567996456321539"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
