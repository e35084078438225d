<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="8" generation="9" fitness="184.24889625963783" valid="true" heading_deg="70.2810696973021"/>
  <GenH>
    <mul>
      <const value="0.5744367704167053"/>
      <sin>
        <add>
          <mul>
            <const value="1.178271368874724"/>
            <time/>
          </mul>
          <mul>
            <const value="1.9968783816180935"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4573277744126378"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.178271368874724"/>
              <time/>
            </mul>
            <mul>
              <const value="1.9968783816180935"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="1.4607465582847636"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
