<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta source="results/full/sidewinding/runs/run_10/best.xml"/>
  <GenH>
    <div>
      <mul>
        <Pi/>
        <segment_ID/>
      </mul>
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
