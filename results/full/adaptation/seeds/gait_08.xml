<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta source="results/full/sidewinding/runs/run_08/best.xml"/>
  <GenH>
    <sin>
      <sub>
        <add>
          <Pi/>
          <segment_ID/>
        </add>
        <sub>
          <time/>
          <segment_ID/>
        </sub>
      </sub>
    </sin>
  </GenH>
  <GenV>
    <sin>
      <mul>
        <sin>
          <ADF/>
        </sin>
        <add>
          <const value="1.0979595663455237"/>
          <ADF/>
        </add>
      </mul>
    </sin>
  </GenV>
</genome>
