<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.475, amp_v 0.475, omega_t 0.835/step, omega_s 1.771/joint, phase 1.571" fitness="122.794286532841" heading_deg="76.56455080691231"/>
  <GenH>
    <mul>
      <const value="0.475"/>
      <sin>
        <add>
          <mul>
            <const value="0.8353981633974483"/>
            <time/>
          </mul>
          <mul>
            <const value="1.7707963267948965"/>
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
              <const value="0.8353981633974483"/>
              <time/>
            </mul>
            <mul>
              <const value="1.7707963267948965"/>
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
