<?xml version="1.0" encoding="UTF-8"?>
<!-- Lateral undulation: one travelling wave of horizontal-plane bending, none in the vertical plane:
       GenH = 0
       GenV = 0.8 sin(0.2 t + 1.0 j)
     With the seed's isotropic Coulomb friction the body has no preferred sliding direction, so lateral
     undulation moves it forward only slowly: the "much inferior" forward locomotion of seed Section 3.1. -->
<genome>
  <meta name="forward" note="lateral undulation, A=0.8 rad, omega_t=0.2 rad/step, omega_s=1.0 rad/joint"/>
  <GenH>
    <const value="0"/>
  </GenH>
  <GenV>
    <mul>
      <const value="0.8"/>
      <sin>
        <add>
          <mul><const value="0.2"/><time/></mul>
          <mul><const value="1"/><segment_ID/></mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
