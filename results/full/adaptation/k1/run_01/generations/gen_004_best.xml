<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="4" fitness="17.030882950821027" valid="true" heading_deg="76.83647037562385"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <mul>
        <div>
          <Pi/>
          <cos>
            <add>
              <segment_ID/>
              <segment_ID/>
            </add>
          </cos>
        </div>
        <Pi/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <add>
      <sub>
        <div>
          <segment_ID/>
          <ADF/>
        </div>
        <sub>
          <const value="0.2930858514681072"/>
          <Pi/>
        </sub>
      </sub>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
