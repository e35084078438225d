<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="20" fitness="68.89067390072137" valid="true" heading_deg="12.094349586792267"/>
  <GenH>
    <sub>
      <sub>
        <Pi/>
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
