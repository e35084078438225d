<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="13" fitness="14.882968307254542" valid="true" heading_deg="60.064094560759834"/>
  <GenH>
    <sub>
      <sin>
        <sin>
          <const value="1.3167388684950962"/>
        </sin>
      </sin>
      <sin>
        <time/>
      </sin>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <add>
          <sin>
            <segment_ID/>
          </sin>
          <sin>
            <ADF/>
          </sin>
        </add>
      </sin>
      <ADF/>
    </mul>
  </GenV>
</genome>
