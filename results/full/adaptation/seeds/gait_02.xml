<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta source="results/full/sidewinding/runs/run_02/best.xml"/>
  <GenH>
    <cos>
      <time/>
    </cos>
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
