<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="11" fitness="47.80969163284644" valid="true" heading_deg="89.72693894811118"/>
  <GenH>
    <sin>
      <cos>
        <add>
          <div>
            <add>
              <time/>
              <time/>
            </add>
            <mul>
              <const value="1.8998715417201053"/>
              <const value="1.2338084549132744"/>
            </mul>
          </div>
          <const value="1.4653888507417483"/>
        </add>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <div>
      <ADF/>
      <sub>
        <cos>
          <sin>
            <time/>
          </sin>
        </cos>
        <add>
          <const value="0.553422022504727"/>
          <segment_ID/>
        </add>
      </sub>
    </div>
  </GenV>
</genome>
