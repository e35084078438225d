<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="8" fitness="10.505253453192841" valid="true" heading_deg="35.344541575895846"/>
  <GenH>
    <sin>
      <time/>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
