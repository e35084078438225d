<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="1" fitness="55.07008180892095" valid="true" heading_deg="80.46233349520294"/>
  <GenH>
    <mul>
      <cos>
        <mul>
          <div>
            <mul>
              <const value="1.7836827633202925"/>
              <segment_ID/>
            </mul>
            <sin>
              <Pi/>
            </sin>
          </div>
          <time/>
        </mul>
      </cos>
      <div>
        <segment_ID/>
        <sin>
          <const value="1.5361746334493915"/>
        </sin>
      </div>
    </mul>
  </GenH>
  <GenV>
    <sin>
      <time/>
    </sin>
  </GenV>
</genome>
