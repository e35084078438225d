<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="5" fitness="11.393205544064381" valid="true" heading_deg="70.35830458286371"/>
  <GenH>
    <mul>
      <mul>
        <sin>
          <div>
            <Pi/>
            <const value="0.857970407331957"/>
          </div>
        </sin>
        <add>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
          <mul>
            <Pi/>
            <segment_ID/>
          </mul>
        </add>
      </mul>
      <add>
        <div>
          <mul>
            <Pi/>
            <segment_ID/>
          </mul>
          <sub>
            <Pi/>
            <const value="1.871544727449666"/>
          </sub>
        </div>
        <add>
          <cos>
            <segment_ID/>
          </cos>
          <sub>
            <Pi/>
            <const value="1.8760990296144215"/>
          </sub>
        </add>
      </add>
    </mul>
  </GenH>
  <GenV>
    <add>
      <sub>
        <sub>
          <cos>
            <ADF/>
          </cos>
          <add>
            <Pi/>
            <segment_ID/>
          </add>
        </sub>
        <div>
          <sin>
            <segment_ID/>
          </sin>
          <sub>
            <const value="1.60356630449697"/>
            <time/>
          </sub>
        </div>
      </sub>
      <mul>
        <div>
          <add>
            <const value="0.6033186167793856"/>
            <time/>
          </add>
          <sub>
            <segment_ID/>
            <Pi/>
          </sub>
        </div>
        <sin>
          <cos>
            <const value="0.9030660890073829"/>
          </cos>
        </sin>
      </mul>
    </add>
  </GenV>
</genome>
