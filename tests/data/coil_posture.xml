<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <!-- The best of the first full run (seed 1, whole-trial fitness): every joint driven to a fixed
       angle, the body coils into a helix that topples and rolls ~3 units once (docs/RESULTS.md). -->
  <meta seed="1" generation="5" fitness="26.12849313090955" valid="true" heading_deg="4.598812820441101"/>
  <GenH>
    <sub>
      <div>
        <add>
          <div>
            <const value="0.6596377768083646"/>
            <time/>
          </div>
          <sin>
            <Pi/>
          </sin>
        </add>
        <sin>
          <const value="1.7633483238153445"/>
        </sin>
      </div>
      <Pi/>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <ADF/>
      <div>
        <const value="0.5603821018523483"/>
        <ADF/>
      </div>
    </mul>
  </GenV>
</genome>
