<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="2" fitness="7.538439328389483" valid="true" heading_deg="41.058306424071105"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <Pi/>
    </div>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <div>
          <Pi/>
          <Pi/>
        </div>
      </sin>
    </sin>
  </GenV>
</genome>
