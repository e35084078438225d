<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta name="tuned-serpenoid" note="amp_h 0.508, amp_v 0.436, omega_t 1.216/step, omega_s 1.920/joint, phase 1.328" fitness="191.09283366278646" heading_deg="80.26027566176393"/>
  <GenH>
    <mul>
      <const value="0.5080019858609796"/>
      <sin>
        <add>
          <mul>
            <const value="1.2163407887990687"/>
            <time/>
          </mul>
          <mul>
            <const value="1.9196671395855973"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4363420511290908"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.2163407887990687"/>
              <time/>
            </mul>
            <mul>
              <const value="1.9196671395855973"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.4225718986058404"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
