<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="21" fitness="68.90089017113985" valid="true" heading_deg="2.7956273555558444"/>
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
      <sin>
        <Pi/>
      </sin>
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
