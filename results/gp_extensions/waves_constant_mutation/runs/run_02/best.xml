<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="8" fitness="17.47260123104896" valid="true" heading_deg="82.82790122819263"/>
  <GenH>
    <mul>
      <div>
        <mul>
          <cos>
            <Pi/>
          </cos>
          <sub>
            <Pi/>
            <segment_ID/>
          </sub>
        </mul>
        <div>
          <sub>
            <time/>
            <const value="0.1623354923549563"/>
          </sub>
          <add>
            <Pi/>
            <Pi/>
          </add>
        </div>
      </div>
      <cos>
        <mul>
          <add>
            <time/>
            <const value="0.8774176235635964"/>
          </add>
          <cos>
            <Pi/>
          </cos>
        </mul>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <ADF/>
      <div>
        <mul>
          <sub>
            <time/>
            <time/>
          </sub>
          <sin>
            <const value="0.5505374486446892"/>
          </sin>
        </mul>
        <mul>
          <sub>
            <time/>
            <time/>
          </sub>
          <sin>
            <const value="0.6638990257087742"/>
          </sin>
        </mul>
      </div>
    </mul>
  </GenV>
</genome>
