<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="20" fitness="30.78667137815948" valid="true" heading_deg="18.25989766948684"/>
  <GenH>
    <div>
      <sin>
        <add>
          <segment_ID/>
          <time/>
        </add>
      </sin>
      <segment_ID/>
    </div>
  </GenH>
  <GenV>
    <add>
      <sin>
        <time/>
      </sin>
      <sin>
        <sin>
          <Pi/>
        </sin>
      </sin>
    </add>
  </GenV>
</genome>
