<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="5" fitness="35.06903455594284" valid="true" heading_deg="87.67036288461112"/>
  <GenH>
    <sin>
      <mul>
        <mul>
          <const value="1.1783272589202183"/>
          <const value="0.5379572069990799"/>
        </mul>
        <cos>
          <sub>
            <time/>
            <const value="0.09912671069009216"/>
          </sub>
        </cos>
      </mul>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
