<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <!-- A compound serpenoid with omega_s = 2 rad/joint (the best of issue 16's CRS2-distinct run 9, amp_h
       moved to 0.63) that lifts the whole body for exactly one control step (0.05 s) at 20 and at 40
       physics sub-steps: the launch rule's bound, reached but not exceeded (tests/sim/trial_validity_test). -->
  <meta seed="9" generation="0"/>
  <GenH>
    <mul>
      <const value="0.63"/>
      <sin>
        <add>
          <mul>
            <const value="1.3319947125659284"/>
            <time/>
          </mul>
          <mul>
            <const value="2"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.5343765621714457"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.3319947125659284"/>
              <time/>
            </mul>
            <mul>
              <const value="2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.41720520429399055"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
