<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <!-- Evolved, not designed: the best of a full Table 1 run (snakebot experiment sidewinding, gp.seed 1,
       population 200, generations 0-30, default fitness; docs/RESULTS.md). A travelling wave along the
       body, GenH = sin(0.306 + time/pi + pi/time + j^2/(j + 1.45)), GenV = GenH/pi: fitness 87.06
       (90.54 at 4x the physics sub-steps), heading 63.5 degrees. `snakebot replay` it to watch. -->
  <meta seed="1" generation="26" fitness="87.05801224351113" valid="true" heading_deg="63.53115412250428"/>
  <GenH>
    <sin>
      <add>
        <sub>
          <const value="0.3064266734389516"/>
          <div>
            <cos>
              <Pi/>
            </cos>
            <div>
              <Pi/>
              <time/>
            </div>
          </div>
        </sub>
        <add>
          <div>
            <Pi/>
            <time/>
          </div>
          <div>
            <mul>
              <segment_ID/>
              <segment_ID/>
            </mul>
            <add>
              <segment_ID/>
              <const value="1.4516483080982991"/>
            </add>
          </div>
        </add>
      </add>
    </sin>
  </GenH>
  <GenV>
    <div>
      <ADF/>
      <Pi/>
    </div>
  </GenV>
</genome>
