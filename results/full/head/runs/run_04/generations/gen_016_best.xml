<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="16" fitness="68.7246361231361" valid="true" heading_deg="39.33395121236072"/>
  <GenH>
    <sub>
      <sub>
        <sub>
          <Pi/>
          <time/>
        </sub>
        <time/>
      </sub>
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
