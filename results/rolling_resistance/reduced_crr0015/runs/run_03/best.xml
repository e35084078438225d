<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="7" fitness="13.767837720750371" valid="true" heading_deg="20.942948896003635"/>
  <GenH>
    <add>
      <div>
        <cos>
          <Pi/>
        </cos>
        <cos>
          <time/>
        </cos>
      </div>
      <div>
        <sub>
          <const value="0.7991570784819189"/>
          <segment_ID/>
        </sub>
        <div>
          <sub>
            <const value="0.7991570784819189"/>
            <segment_ID/>
          </sub>
          <sub>
            <segment_ID/>
            <const value="1.0990662675199683"/>
          </sub>
        </div>
      </div>
    </add>
  </GenH>
  <GenV>
    <div>
      <mul>
        <ADF/>
        <Pi/>
      </mul>
      <div>
        <sin>
          <div>
            <time/>
            <time/>
          </div>
        </sin>
        <sin>
          <const value="1.3377480395275854"/>
        </sin>
      </div>
    </div>
  </GenV>
</genome>
