<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta source="results/full/sidewinding/runs/run_03/best.xml"/>
  <GenH>
    <cos>
      <add>
        <const value="1.049432142245976"/>
        <time/>
      </add>
    </cos>
  </GenH>
  <GenV>
    <add>
      <cos>
        <time/>
      </cos>
      <sin>
        <ADF/>
      </sin>
    </add>
  </GenV>
</genome>
