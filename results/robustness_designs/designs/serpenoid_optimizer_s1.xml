<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.548, amp_v 0.468, omega_t 1.142/step, omega_s 1.888/joint, phase 1.342" fitness="192.32140577551732" heading_deg="76.76699945171279"/>
  <GenH>
    <mul>
      <const value="0.5482999311172481"/>
      <sin>
        <add>
          <mul>
            <const value="1.142064075246023"/>
            <time/>
          </mul>
          <mul>
            <const value="1.8883334197496298"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.46840257134501195"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.142064075246023"/>
              <time/>
            </mul>
            <mul>
              <const value="1.8883334197496298"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.42707657278505107"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
