<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="10" fitness="12.411264243897564" valid="true" heading_deg="74.02598734538618"/>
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
      <cos>
        <mul>
          <add>
            <time/>
            <const value="0.8774176235635964"/>
          </add>
          <cos>
            <Pi/>
          </cos>
        </mul>
      </cos>
    </add>
  </GenH>
  <GenV>
    <add>
      <div>
        <sub>
          <const value="1.1964265480767686"/>
          <ADF/>
        </sub>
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
