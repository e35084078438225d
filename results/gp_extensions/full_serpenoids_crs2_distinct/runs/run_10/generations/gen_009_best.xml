<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="10" generation="9" fitness="186.04417433039364" valid="true" heading_deg="78.16705928801751"/>
  <GenH>
    <mul>
      <const value="0.5250587178385823"/>
      <sin>
        <add>
          <mul>
            <const value="1.2720522751174697"/>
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
      <const value="0.4623103471943365"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.2720522751174697"/>
              <time/>
            </mul>
            <mul>
              <const value="2"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="1.4382391859693335"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
