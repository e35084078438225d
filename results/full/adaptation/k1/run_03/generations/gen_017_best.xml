<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="17" fitness="25.771597501200247" valid="true" heading_deg="86.80813857378853"/>
  <GenH>
    <sin>
      <add>
        <add>
          <sin>
            <time/>
          </sin>
          <Pi/>
        </add>
        <mul>
          <div>
            <add>
              <div>
                <mul>
                  <segment_ID/>
                  <const value="0.5382597097556456"/>
                </mul>
                <div>
                  <const value="1.8655661697537294"/>
                  <time/>
                </div>
              </div>
              <mul>
                <mul>
                  <segment_ID/>
                  <Pi/>
                </mul>
                <cos>
                  <const value="0.7657688592291072"/>
                </cos>
              </mul>
            </add>
            <div>
              <mul>
                <mul>
                  <segment_ID/>
                  <Pi/>
                </mul>
                <div>
                  <const value="1.8655661697537294"/>
                  <time/>
                </div>
              </mul>
              <sin>
                <cos>
                  <time/>
                </cos>
              </sin>
            </div>
          </div>
          <time/>
        </mul>
      </add>
    </sin>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <div>
          <time/>
          <ADF/>
        </div>
        <const value="1.68532554808011"/>
      </sub>
    </cos>
  </GenV>
</genome>
