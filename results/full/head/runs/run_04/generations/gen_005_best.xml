<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="5" fitness="59.77116579320465" valid="true" heading_deg="86.28755889294769"/>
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
      <cos>
        <cos>
          <Pi/>
        </cos>
      </cos>
    </mul>
  </GenV>
</genome>
