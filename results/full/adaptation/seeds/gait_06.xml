<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta source="results/full/sidewinding/runs/run_06/best.xml"/>
  <GenH>
    <cos>
      <mul>
        <cos>
          <const value="0.8257589188748122"/>
        </cos>
        <add>
          <time/>
          <Pi/>
        </add>
      </mul>
    </cos>
  </GenH>
  <GenV>
    <sub>
      <ADF/>
      <sub>
        <div>
          <ADF/>
          <const value="0.6300655767793135"/>
        </div>
        <ADF/>
      </sub>
    </sub>
  </GenV>
</genome>
