<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="146.38472750095553" valid="true" heading_deg="69.52836396008593"/>
  <GenH>
    <mul>
      <const value="0.6117526283380268"/>
      <sin>
        <add>
          <mul>
            <const value="0.6930773790576056"/>
            <time/>
          </mul>
          <mul>
            <const value="1.5195709329970652"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.48607101825169163"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.6930773790576056"/>
              <time/>
            </mul>
            <mul>
              <const value="1.5258209329970651"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.49823979039291255"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
