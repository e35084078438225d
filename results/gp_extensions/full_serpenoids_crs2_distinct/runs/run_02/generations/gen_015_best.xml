<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="15" fitness="182.60035753944047" valid="true" heading_deg="75.8580071254369"/>
  <GenH>
    <mul>
      <const value="0.6753062066380696"/>
      <sin>
        <add>
          <mul>
            <const value="1.0980895696460764"/>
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
      <const value="0.6070820665565374"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.0980895696460764"/>
              <time/>
            </mul>
            <mul>
              <const value="2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.5114445035032759"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
