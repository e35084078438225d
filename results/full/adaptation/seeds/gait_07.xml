<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta source="results/full/sidewinding/runs/run_07/best.xml"/>
  <GenH>
    <cos>
      <sub>
        <sin>
          <const value="0.32893207135690194"/>
        </sin>
        <time/>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <div>
      <sin>
        <time/>
      </sin>
      <div>
        <Pi/>
        <Pi/>
      </div>
    </div>
  </GenV>
</genome>
