<?xml version="1.0" encoding="UTF-8"?>
<!-- Both actuators of every joint hold 0 rad for the whole trial: the body lies still. A baseline for
     the trial (its fitness should be ~0) and the smallest valid genome. -->
<genome>
  <meta name="motionless" note="GenH = GenV = 0: every joint stays straight; expected fitness about 0"/>
  <GenH>
    <const value="0"/>
  </GenH>
  <GenV>
    <const value="0"/>
  </GenV>
</genome>
