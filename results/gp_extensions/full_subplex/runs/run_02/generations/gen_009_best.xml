<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="9" fitness="60.993685601088" valid="true" heading_deg="80.0997704456548"/>
  <GenH>
    <mul>
      <cos>
        <mul>
          <div>
            <mul>
              <const value="1.8836827633202926"/>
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
          <const value="1.6361746334493916"/>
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
