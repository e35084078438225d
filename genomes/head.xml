<?xml version="1.0" encoding="UTF-8"?>
<!-- A standstill posture for the head task (docs/TASKS.md), the hand design for the GP to beat: the
     horizontal actuators lift the front of the body, steeply towards the head, the vertical ones hold
     the body straight:
       GenH = 0 - 4 (j / 13)^8     (joint j; 13 = the last joint, next to the head; clamped to the stops:
                                    joints 11..13 at the -50 degree stop, joint 10 at -28, 9 at -12 deg)
       GenV = 0
     Negative GenH lifts the next segment. (j / 13)^8 is written out as products of j * (1/13).
     Of the family GenH = -K (j/13)^n (K in 1, 2, 4, 8; n in 4, 8, 16, 32) this one holds the head
     highest: 2.25 diameters (15 % of the body length) for fitness 62 (docs/TASKS.md). -->
<genome>
  <meta name="head" note="GenH = -4 (segment_ID/13)^8, GenV = 0: the front curls up, the head held about 2.2 diameters high"/>
  <GenH>
    <sub>
      <const value="0"/>
      <mul>
        <mul>
          <const value="2"/>
          <const value="2"/>
        </mul>
        <mul>
          <mul>
            <mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
            </mul>
            <mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
            </mul>
          </mul>
          <mul>
            <mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
            </mul>
            <mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
              <mul>
                <segment_ID/>
                <const value="0.076923076923076927"/>
              </mul>
            </mul>
          </mul>
        </mul>
      </mul>
    </sub>
  </GenH>
  <GenV>
    <const value="0"/>
  </GenV>
</genome>
