<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="12" fitness="52.92431320493688" valid="true" heading_deg="86.1913590167323"/>
  <GenH>
    <sin>
      <cos>
        <time/>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <sub>
        <time/>
        <sin>
          <time/>
        </sin>
      </sub>
    </sin>
  </GenV>
</genome>
