<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="2" fitness="48.437217875905894" valid="true" heading_deg="83.95899010812013"/>
  <GenH>
    <div>
      <cos>
        <sub>
          <segment_ID/>
          <time/>
        </sub>
      </cos>
      <add>
        <const value="1.8153516122158142"/>
        <cos>
          <sub>
            <const value="0.32268169055524076"/>
            <cos>
              <segment_ID/>
            </cos>
          </sub>
        </cos>
      </add>
    </div>
  </GenH>
  <GenV>
    <div>
      <segment_ID/>
      <div>
        <mul>
          <mul>
            <mul>
              <segment_ID/>
              <segment_ID/>
            </mul>
            <Pi/>
          </mul>
          <mul>
            <cos>
              <ADF/>
            </cos>
            <const value="0.25222125511592886"/>
          </mul>
        </mul>
        <sin>
          <time/>
        </sin>
      </div>
    </div>
  </GenV>
</genome>
