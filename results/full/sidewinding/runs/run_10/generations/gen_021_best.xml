<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="21" fitness="35.23798426622128" valid="true" heading_deg="89.66853285808274"/>
  <GenH>
    <div>
      <div>
        <time/>
        <segment_ID/>
      </div>
      <div>
        <segment_ID/>
        <cos>
          <time/>
        </cos>
      </div>
    </div>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
