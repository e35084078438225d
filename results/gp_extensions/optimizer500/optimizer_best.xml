<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.431, amp_v 0.424, omega_t 1.162/step, omega_s 1.825/joint, phase 1.262" fitness="180.98031591274844" heading_deg="76.12094617359706"/>
  <GenH>
    <mul>
      <const value="0.43119551372379694"/>
      <sin>
        <add>
          <mul>
            <const value="1.161572004523745"/>
            <time/>
          </mul>
          <mul>
            <const value="1.824908418086458"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4235384803170784"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.161572004523745"/>
              <time/>
            </mul>
            <mul>
              <const value="1.824908418086458"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.4015898185434285"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
