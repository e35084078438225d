<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="28" fitness="60.600880428109114" valid="true" heading_deg="46.587848353716666"/>
  <GenH>
    <mul>
      <div>
        <sin>
          <const value="0.3568792196306929"/>
        </sin>
        <Pi/>
      </div>
      <cos>
        <sub>
          <sin>
            <Pi/>
          </sin>
          <add>
            <segment_ID/>
            <time/>
          </add>
        </sub>
      </cos>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <mul>
        <div>
          <sin>
            <const value="1.4276510484329434"/>
          </sin>
          <sin>
            <sin>
              <ADF/>
            </sin>
          </sin>
        </div>
        <segment_ID/>
      </mul>
      <segment_ID/>
    </mul>
  </GenV>
</genome>
