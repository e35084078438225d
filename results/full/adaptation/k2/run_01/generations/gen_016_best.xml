<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="16" fitness="24.761186929757642" valid="true" heading_deg="77.85964004729358"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <mul>
        <mul>
          <Pi/>
          <cos>
            <sin>
              <Pi/>
            </sin>
          </cos>
        </mul>
        <Pi/>
      </mul>
    </div>
  </GenH>
  <GenV>
    <add>
      <add>
        <sub>
          <div>
            <segment_ID/>
            <ADF/>
          </div>
          <sub>
            <ADF/>
            <Pi/>
          </sub>
        </sub>
        <const value="0.1128413254000411"/>
      </add>
      <const value="0.1128413254000411"/>
    </add>
  </GenV>
</genome>
