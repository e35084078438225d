<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="7" fitness="21.32458901014746" valid="true" heading_deg="56.673396104659645"/>
  <GenH>
    <div>
      <time/>
      <Pi/>
    </div>
  </GenH>
  <GenV>
    <add>
      <cos>
        <div>
          <cos>
            <sin>
              <time/>
            </sin>
          </cos>
          <mul>
            <time/>
            <const value="0.641676966375714"/>
          </mul>
        </div>
      </cos>
      <sin>
        <sin>
          <mul>
            <ADF/>
            <Pi/>
          </mul>
        </sin>
      </sin>
    </add>
  </GenV>
</genome>
