<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="6" fitness="145.28254015939356" valid="true" heading_deg="74.84913062720877"/>
  <GenH>
    <mul>
      <const value="0.36414254278889013"/>
      <sin>
        <add>
          <mul>
            <const value="0.8030070028877645"/>
            <time/>
          </mul>
          <mul>
            <const value="1.2802931461855818"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.34359061172783045"/>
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
