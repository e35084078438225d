<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="18" fitness="63.55780583401852" valid="true" heading_deg="81.50982635211315"/>
  <GenH>
    <mul>
      <div>
        <Pi/>
        <const value="1.0891061484244695"/>
      </div>
      <cos>
        <Pi/>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <Pi/>
      </sin>
    </sin>
  </GenV>
</genome>
