<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="2" fitness="41.8837111473679" valid="true" heading_deg="88.57337821503707"/>
  <GenH>
    <sin>
      <sin>
        <sin>
          <cos>
            <time/>
          </cos>
        </sin>
      </sin>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
