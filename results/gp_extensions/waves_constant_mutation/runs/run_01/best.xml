<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="4" fitness="16.72014407439789" valid="true" heading_deg="10.305467645394932"/>
  <GenH>
    <sub>
      <add>
        <sub>
          <mul>
            <const value="1.1204242272006506"/>
            <segment_ID/>
          </mul>
          <mul>
            <Pi/>
            <const value="0.8782049293815994"/>
          </mul>
        </sub>
        <add>
          <mul>
            <sin>
              <time/>
            </sin>
            <add>
              <const value="0.6441476648573681"/>
              <segment_ID/>
            </add>
          </mul>
          <div>
            <mul>
              <segment_ID/>
              <segment_ID/>
            </mul>
            <add>
              <segment_ID/>
              <const value="1.4516483080982991"/>
            </add>
          </div>
        </add>
      </add>
      <sin>
        <cos>
          <add>
            <cos>
              <segment_ID/>
            </cos>
            <div>
              <const value="1.0995466861041328"/>
              <segment_ID/>
            </div>
          </add>
        </cos>
      </sin>
    </sub>
  </GenH>
  <GenV>
    <sub>
      <mul>
        <mul>
          <add>
            <div>
              <const value="1.6134875322764712"/>
              <Pi/>
            </div>
            <sin>
              <time/>
            </sin>
          </add>
          <cos>
            <mul>
              <const value="0.5457234179094528"/>
              <segment_ID/>
            </mul>
          </cos>
        </mul>
        <add>
          <cos>
            <add>
              <time/>
              <Pi/>
            </add>
          </cos>
          <mul>
            <div>
              <ADF/>
              <const value="0.2951808911290066"/>
            </div>
            <sub>
              <const value="1.8012381274866687"/>
              <ADF/>
            </sub>
          </mul>
        </add>
      </mul>
      <sub>
        <mul>
          <cos>
            <add>
              <Pi/>
              <segment_ID/>
            </add>
          </cos>
          <mul>
            <div>
              <Pi/>
              <const value="0.4032780923459369"/>
            </div>
            <sin>
              <ADF/>
            </sin>
          </mul>
        </mul>
        <sin>
          <cos>
            <sin>
              <ADF/>
            </sin>
          </cos>
        </sin>
      </sub>
    </sub>
  </GenV>
</genome>
