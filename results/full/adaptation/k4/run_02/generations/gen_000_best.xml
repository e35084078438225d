<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="9.772778118393726" valid="true" heading_deg="17.870134928700505"/>
  <GenH>
    <sin>
      <sin>
        <time/>
      </sin>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <add>
          <const value="1.1176857819127768"/>
          <const value="1.2936006094856622"/>
        </add>
      </sin>
    </sin>
  </GenV>
</genome>
