<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.450, amp_v 0.450, omega_t 0.400/step, omega_s 1.200/joint, phase 1.571" fitness="34.62145339230586" heading_deg="27.880059571490467"/>
  <GenH>
    <mul>
      <const value="0.45"/>
      <sin>
        <add>
          <mul>
            <const value="0.39999999999999997"/>
            <time/>
          </mul>
          <mul>
            <const value="1.2"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.45"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.39999999999999997"/>
              <time/>
            </mul>
            <mul>
              <const value="1.2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.5"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
