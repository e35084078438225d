<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="3" fitness="190.19693379882975" valid="true" heading_deg="79.98739526993563"/>
  <GenH>
    <mul>
      <const value="0.48652245381412024"/>
      <sin>
        <add>
          <mul>
            <const value="1.2779292724927611"/>
            <time/>
          </mul>
          <mul>
            <const value="1.9001318681232033"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.4371846524226916"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.2779292724927611"/>
              <time/>
            </mul>
            <mul>
              <const value="1.9001318681232033"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.42225657409333606"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
