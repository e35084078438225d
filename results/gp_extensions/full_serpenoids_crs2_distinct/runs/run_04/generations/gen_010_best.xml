<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="10" fitness="180.67978097021248" valid="true" heading_deg="80.41904017160712"/>
  <GenH>
    <mul>
      <const value="0.4899246341925665"/>
      <sin>
        <add>
          <mul>
            <const value="0.9476736629200561"/>
            <time/>
          </mul>
          <mul>
            <const value="1.7559359149482903"/>
            <segment_ID/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.43396378437589683"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.9476736629200561"/>
              <time/>
            </mul>
            <mul>
              <const value="1.7559359149482903"/>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.43492476446028355"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
