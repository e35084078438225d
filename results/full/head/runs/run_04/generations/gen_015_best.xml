<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="15" fitness="68.53035094844553" valid="true" heading_deg="18.758286998847325"/>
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
        <sin>
          <const value="1.5738677090770015"/>
        </sin>
      </mul>
      <cos>
        <div>
          <mul>
            <Pi/>
            <const value="0.5912995088304938"/>
          </mul>
          <Pi/>
        </div>
      </cos>
    </mul>
  </GenV>
</genome>
