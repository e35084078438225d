<?xml version="1.0" encoding="UTF-8"?>
<!-- Compound-serpenoid sidewinding (Tesch et al., Advanced Robotics 2009), the human design the GP has to
     beat: two travelling waves of one frequency, a quarter period apart, for joint j at control step t:
       GenH = 0.3 sin(0.2 t + 0.8 j)     (horizontal actuator: bending in the vertical plane)
       GenV = 0.3 cos(0.2 t + 0.8 j)     (vertical actuator: bending in the horizontal plane)
     0.2 rad per 50 ms step = 4 rad/s; 0.8 rad per joint = 1.8 waves along the body.
     Chosen from a grid over amplitude, temporal and spatial frequency as the fastest gait whose result
     is stable under finer physics steps (docs/MODEL.md). -->
<genome>
  <meta name="sidewinding" note="compound serpenoid, A=0.3 rad, omega_t=0.2 rad/step, omega_s=0.8 rad/joint, phase pi/2"/>
  <GenH>
    <mul>
      <const value="0.3"/>
      <sin>
        <add>
          <mul><const value="0.2"/><time/></mul>
          <mul><const value="0.8"/><segment_ID/></mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.3"/>
      <cos>
        <add>
          <mul><const value="0.2"/><time/></mul>
          <mul><const value="0.8"/><segment_ID/></mul>
        </add>
      </cos>
    </mul>
  </GenV>
</genome>
