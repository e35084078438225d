<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="6" generation="5" fitness="180.00508686822877" valid="true" heading_deg="70.71258253027692"/>
  <GenH>
    <mul>
      <const value="0.5670949066948411"/>
      <sin>
        <add>
          <mul>
            <const value="1.0409116743281908"/>
            <time/>
          </mul>
          <mul>
            <const value="1.8810128146747604"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.49642208264063886"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="1.0409116743281908"/>
              <time/>
            </mul>
            <mul>
              <const value="1.8810128146747604"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.41661602953607263"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
