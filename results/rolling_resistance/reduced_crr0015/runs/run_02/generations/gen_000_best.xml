<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="0" fitness="1.6786729902946524" valid="true" heading_deg="63.858808911219185"/>
  <GenH>
    <add>
      <add>
        <cos>
          <sub>
            <time/>
            <const value="1.710903883163895"/>
          </sub>
        </cos>
        <div>
          <sin>
            <segment_ID/>
          </sin>
          <cos>
            <time/>
          </cos>
        </div>
      </add>
      <add>
        <sin>
          <cos>
            <const value="1.1043258535067202"/>
          </cos>
        </sin>
        <div>
          <cos>
            <segment_ID/>
          </cos>
          <add>
            <Pi/>
            <const value="0.5736327777676651"/>
          </add>
        </div>
      </add>
    </add>
  </GenH>
  <GenV>
    <div>
      <sin>
        <mul>
          <cos>
            <const value="1.4490581772657156"/>
          </cos>
          <sin>
            <const value="1.2534065220586847"/>
          </sin>
        </mul>
      </sin>
      <sub>
        <mul>
          <sub>
            <segment_ID/>
            <Pi/>
          </sub>
          <mul>
            <Pi/>
            <const value="0.9070250028990965"/>
          </mul>
        </mul>
        <sub>
          <div>
            <ADF/>
            <ADF/>
          </div>
          <sin>
            <segment_ID/>
          </sin>
        </sub>
      </sub>
    </div>
  </GenV>
</genome>
