<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="20" fitness="103.76765403540082" valid="true" heading_deg="84.74883198947087"/>
  <GenH>
    <add>
      <cos>
        <add>
          <sin>
            <cos>
              <segment_ID/>
            </cos>
          </sin>
          <div>
            <mul>
              <time/>
              <Pi/>
            </mul>
            <Pi/>
          </div>
        </add>
      </cos>
      <sin>
        <time/>
      </sin>
    </add>
  </GenH>
  <GenV>
    <sub>
      <sin>
        <div>
          <time/>
          <const value="1.0025902180876927"/>
        </div>
      </sin>
      <sin>
        <mul>
          <const value="1.026345996936851"/>
          <ADF/>
        </mul>
      </sin>
    </sub>
  </GenV>
</genome>
