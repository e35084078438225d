<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="13" fitness="20.161920813194715" valid="true" heading_deg="85.91286442853486"/>
  <GenH>
    <cos>
      <div>
        <div>
          <sin>
            <div>
              <const value="0.9066955057817834"/>
              <Pi/>
            </div>
          </sin>
          <mul>
            <div>
              <const value="0.9066955057817834"/>
              <Pi/>
            </div>
            <sin>
              <segment_ID/>
            </sin>
          </mul>
        </div>
        <sub>
          <sin>
            <time/>
          </sin>
          <sub>
            <Pi/>
            <Pi/>
          </sub>
        </sub>
      </div>
    </cos>
  </GenH>
  <GenV>
    <div>
      <div>
        <cos>
          <const value="1.1264282727876354"/>
        </cos>
        <const value="0.7502183604323605"/>
      </div>
      <ADF/>
    </div>
  </GenV>
</genome>
