<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.662, amp_v 0.475, omega_t 0.835/step, omega_s 1.771/joint, phase 1.571" fitness="123.61737113659268" heading_deg="74.926046605557"/>
  <GenH>
    <mul>
      <const value="0.6625"/>
      <sin>
        <add>
          <mul>
            <const value="0.8353981633974482"/>
            <time/>
          </mul>
          <mul>
            <const value="1.7707963267948967"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.475"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.8353981633974482"/>
              <time/>
            </mul>
            <mul>
              <const value="1.7707963267948967"/>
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
