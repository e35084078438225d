<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="9" fitness="12.67368775240947" valid="true" heading_deg="21.028846078526414"/>
  <GenH>
    <mul>
      <div>
        <cos>
          <const value="1.3787482603119787"/>
        </cos>
        <cos>
          <sin>
            <time/>
          </sin>
        </cos>
      </div>
      <time/>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <sub>
        <sin>
          <ADF/>
        </sin>
        <time/>
      </sub>
      <sin>
        <ADF/>
      </sin>
    </mul>
  </GenV>
</genome>
