<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="12" fitness="180.20247837325948" valid="true" heading_deg="73.56875364670893"/>
  <GenH>
    <mul>
      <const value="0.5842987469498654"/>
      <sin>
        <add>
          <mul>
            <const value="1.1176176340768524"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.6274702443028344"/>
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
      <const value="0.5159336193429691"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.1176176340768524"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.6274702443028344"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.44358527452690605"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
