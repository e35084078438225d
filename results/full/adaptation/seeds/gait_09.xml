<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta source="results/full/sidewinding/runs/run_09/best.xml"/>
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
          <add>
            <Pi/>
            <time/>
          </add>
        </sin>
      </mul>
    </sin>
  </GenV>
</genome>
