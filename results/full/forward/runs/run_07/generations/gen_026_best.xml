<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="26" fitness="35.8517852250091" valid="true" heading_deg="28.795181868141945"/>
  <GenH>
    <div>
      <sin>
        <cos>
          <add>
            <time/>
            <segment_ID/>
          </add>
        </cos>
      </sin>
      <mul>
        <segment_ID/>
        <const value="0.7359573360505591"/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <div>
      <ADF/>
      <div>
        <const value="0.43288625509761625"/>
        <cos>
          <cos>
            <sin>
              <sin>
                <Pi/>
              </sin>
            </sin>
          </cos>
        </cos>
      </div>
    </div>
  </GenV>
</genome>
