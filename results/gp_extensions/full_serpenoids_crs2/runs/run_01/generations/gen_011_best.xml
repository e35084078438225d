<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="11" fitness="115.95859078997246" valid="true" heading_deg="61.02722057399679"/>
  <GenH>
    <mul>
      <const value="0.5051046096604749"/>
      <sin>
        <add>
          <mul>
            <const value="1.052061756077645"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.6261656445719235"/>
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
      <const value="0.29387363613530804"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.0608237079288478"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.6213518759274234"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.1549730348370595"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
