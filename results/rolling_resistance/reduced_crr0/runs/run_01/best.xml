<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="9" fitness="18.4101903923406" valid="true" heading_deg="63.717030027638984"/>
  <GenH>
    <div>
      <div>
        <div>
          <cos>
            <mul>
              <segment_ID/>
              <Pi/>
            </mul>
          </cos>
          <cos>
            <div>
              <const value="1.8277735479511095"/>
              <Pi/>
            </div>
          </cos>
        </div>
        <sub>
          <sin>
            <add>
              <const value="1.3121490533349291"/>
              <const value="1.348934631519117"/>
            </add>
          </sin>
          <mul>
            <sin>
              <Pi/>
            </sin>
            <div>
              <Pi/>
              <const value="1.543603735836703"/>
            </div>
          </mul>
        </sub>
      </div>
      <div>
        <sin>
          <sin>
            <add>
              <const value="0.46882259323574993"/>
              <Pi/>
            </add>
          </sin>
        </sin>
        <add>
          <div>
            <mul>
              <Pi/>
              <segment_ID/>
            </mul>
            <mul>
              <segment_ID/>
              <time/>
            </mul>
          </div>
          <mul>
            <mul>
              <time/>
              <time/>
            </mul>
            <sin>
              <const value="1.555297052047208"/>
            </sin>
          </mul>
        </add>
      </div>
    </div>
  </GenH>
  <GenV>
    <sub>
      <cos>
        <sub>
          <sub>
            <const value="1.5749484019205455"/>
            <Pi/>
          </sub>
          <cos>
            <sub>
              <time/>
              <segment_ID/>
            </sub>
          </cos>
        </sub>
      </cos>
      <mul>
        <sub>
          <div>
            <sub>
              <time/>
              <ADF/>
            </sub>
            <add>
              <time/>
              <const value="0.15439164094293045"/>
            </add>
          </div>
          <sub>
            <sin>
              <const value="0.8093697344329438"/>
            </sin>
            <mul>
              <const value="0.0037007496370364823"/>
              <Pi/>
            </mul>
          </sub>
        </sub>
        <add>
          <sin>
            <sub>
              <Pi/>
              <time/>
            </sub>
          </sin>
          <cos>
            <add>
              <ADF/>
              <ADF/>
            </add>
          </cos>
        </add>
      </mul>
    </sub>
  </GenV>
</genome>
