<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="9" generation="22" fitness="54.581534869306154" valid="true" heading_deg="86.5534800259881"/>
  <GenH>
    <sin>
      <cos>
        <time/>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <Pi/>
        <sin>
          <time/>
        </sin>
      </mul>
    </sin>
  </GenV>
</genome>
