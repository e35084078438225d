<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="10" fitness="68.10485768358969" valid="true" heading_deg="55.44633948732511"/>
  <GenH>
    <sub>
      <Pi/>
      <time/>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <mul>
        <sin>
          <Pi/>
        </sin>
        <sub>
          <div>
            <const value="1.852843242508993"/>
            <const value="1.5738677090770015"/>
          </div>
          <const value="1.0489918399214977"/>
        </sub>
      </mul>
      <time/>
    </mul>
  </GenV>
</genome>
