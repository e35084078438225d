<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="29" fitness="68.90751981434322" valid="true" heading_deg="7.872844659137692"/>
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
        <div>
          <mul>
            <Pi/>
            <const value="0.5912995088304938"/>
          </mul>
          <sin>
            <Pi/>
          </sin>
        </div>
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
