<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.561, amp_v 0.455, omega_t 1.021/step, omega_s 1.784/joint, phase 1.433" fitness="195.09786682154086" heading_deg="74.31249703351283"/>
  <GenH>
    <mul>
      <const value="0.5606056441028502"/>
      <sin>
        <add>
          <mul>
            <const value="1.0205189364598835"/>
            <time/>
          </mul>
          <mul>
            <const value="1.7835116836018938"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.45529136165655726"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.0205189364598835"/>
              <time/>
            </mul>
            <mul>
              <const value="1.7835116836018938"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.45618673709533175"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
