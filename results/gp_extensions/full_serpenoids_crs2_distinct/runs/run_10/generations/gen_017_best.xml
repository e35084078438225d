<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="17" fitness="190.24028317011698" valid="true" heading_deg="74.65926530992051"/>
  <GenH>
    <mul>
      <const value="0.5240615031453715"/>
      <sin>
        <add>
          <mul>
            <const value="1.230188563734476"/>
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
      <const value="0.4760065872054412"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.230188563734476"/>
              <time/>
            </mul>
            <mul>
              <const value="2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="1.436853483820779"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
