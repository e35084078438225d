<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="10" fitness="46.935498714339104" valid="true" heading_deg="88.62851544736321"/>
  <GenH>
    <cos>
      <time/>
    </cos>
  </GenH>
  <GenV>
    <sin>
      <add>
        <sin>
          <time/>
        </sin>
        <div>
          <add>
            <ADF/>
            <div>
              <ADF/>
              <Pi/>
            </div>
          </add>
          <add>
            <mul>
              <time/>
              <ADF/>
            </mul>
            <mul>
              <const value="0.6250948051087053"/>
              <ADF/>
            </mul>
          </add>
        </div>
      </add>
    </sin>
  </GenV>
</genome>
