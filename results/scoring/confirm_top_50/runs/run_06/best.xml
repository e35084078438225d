<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="3" fitness="26.994007279173434" valid="true" heading_deg="21.77543056383266"/>
  <GenH>
    <sin>
      <cos>
        <sub>
          <cos>
            <cos>
              <mul>
                <sub>
                  <cos>
                    <div>
                      <mul>
                        <Pi/>
                        <const value="0.006729728667682622"/>
                      </mul>
                      <div>
                        <segment_ID/>
                        <Pi/>
                      </div>
                    </div>
                  </cos>
                  <Pi/>
                </sub>
                <cos>
                  <const value="1.7122818088136313"/>
                </cos>
              </mul>
            </cos>
          </cos>
          <sin>
            <const value="0.16650672132629563"/>
          </sin>
        </sub>
      </cos>
    </sin>
  </GenH>
  <GenV>
    <sub>
      <cos>
        <div>
          <time/>
          <segment_ID/>
        </div>
      </cos>
      <cos>
        <sin>
          <const value="0.7906229723185287"/>
        </sin>
      </cos>
    </sub>
  </GenV>
</genome>
