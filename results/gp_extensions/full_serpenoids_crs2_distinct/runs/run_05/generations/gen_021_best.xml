<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="21" fitness="177.19889505467083" valid="true" heading_deg="73.34901257624583"/>
  <GenH>
    <mul>
      <const value="0.4957417602642482"/>
      <sin>
        <add>
          <mul>
            <const value="1.2626697113515786"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.6000057240734475"/>
              <Pi/>
            </mul>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.3939303142157769"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.2626697113515786"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.6000057240734475"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.3962517701974688"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
