<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.350, amp_v 0.600, omega_t 0.400/step, omega_s 1.200/joint, phase 1.571" fitness="76.98528582286411" heading_deg="59.84199388770436"/>
  <GenH>
    <mul>
      <const value="0.35"/>
      <sin>
        <add>
          <mul>
            <const value="0.4"/>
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
      <const value="0.6"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.4"/>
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
