<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="8" fitness="31.19213429416408" valid="true" heading_deg="77.25127837179105"/>
  <GenH>
    <div>
      <div>
        <div>
          <cos>
            <time/>
          </cos>
          <cos>
            <div>
              <const value="1.8277735479511095"/>
              <Pi/>
            </div>
          </cos>
        </div>
        <sub>
          <add>
            <div>
              <div>
                <const value="1.8277735479511095"/>
                <Pi/>
              </div>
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
      <mul>
        <sub>
          <div>
            <mul>
              <time/>
              <const value="1.38087852234628"/>
            </mul>
            <sin>
              <time/>
            </sin>
          </div>
          <div>
            <sin>
              <const value="1.4535122949237564"/>
            </sin>
            <sub>
              <segment_ID/>
              <ADF/>
            </sub>
          </div>
        </sub>
        <cos>
          <sub>
            <sub>
              <const value="1.5749484019205455"/>
              <Pi/>
            </sub>
            <cos>
              <Pi/>
            </cos>
          </sub>
        </cos>
      </mul>
      <mul>
        <sub>
          <div>
            <sin>
              <const value="1.4535122949237564"/>
            </sin>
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
