<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="12" fitness="18.025333476623228" valid="true" heading_deg="41.65268925797621"/>
  <GenH>
    <cos>
      <const value="0.976850732900203"/>
    </cos>
  </GenH>
  <GenV>
    <mul>
      <sin>
        <sub>
          <sub>
            <Pi/>
            <Pi/>
          </sub>
          <mul>
            <const value="0.4087422788650348"/>
            <cos>
              <Pi/>
            </cos>
          </mul>
        </sub>
      </sin>
      <div>
        <cos>
          <segment_ID/>
        </cos>
        <cos>
          <sub>
            <time/>
            <segment_ID/>
          </sub>
        </cos>
      </div>
    </mul>
  </GenV>
</genome>
