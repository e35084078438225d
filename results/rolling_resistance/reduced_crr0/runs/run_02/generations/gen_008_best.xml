<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="8" fitness="11.485594863453324" valid="true" heading_deg="77.72522319307184"/>
  <GenH>
    <add>
      <mul>
        <cos>
          <Pi/>
        </cos>
        <cos>
          <const value="0.38254809290763947"/>
        </cos>
      </mul>
      <add>
        <sin>
          <sin>
            <segment_ID/>
          </sin>
        </sin>
        <Pi/>
      </add>
    </add>
  </GenH>
  <GenV>
    <add>
      <div>
        <sin>
          <const value="0.7483071243962716"/>
        </sin>
        <sub>
          <const value="1.1964265480767686"/>
          <ADF/>
        </sub>
      </div>
      <mul>
        <add>
          <segment_ID/>
          <segment_ID/>
        </add>
        <sin>
          <time/>
        </sin>
      </mul>
    </add>
  </GenV>
</genome>
