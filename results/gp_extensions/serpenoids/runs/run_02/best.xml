<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="106.8034786485058" valid="true" heading_deg="74.059904212797"/>
  <GenH>
    <mul>
      <const value="0.17039254278889002"/>
      <sin>
        <add>
          <mul>
            <const value="0.8030070028877644"/>
            <time/>
          </mul>
          <mul>
            <const value="1.3302931461855818"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.2685906117278305"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.8030070028877644"/>
              <time/>
            </mul>
            <mul>
              <const value="1.3302931461855818"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.4206534357617432"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
