<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="2" generation="4" fitness="15.849698476867287" valid="true" heading_deg="63.27849317209869"/>
  <GenH>
    <add>
      <mul>
        <cos>
          <segment_ID/>
        </cos>
        <mul>
          <segment_ID/>
          <Pi/>
        </mul>
      </mul>
      <mul>
        <div>
          <time/>
          <const value="1.1791196247440265"/>
        </div>
        <mul>
          <Pi/>
          <const value="1.9949222239161046"/>
        </mul>
      </mul>
    </add>
  </GenH>
  <GenV>
    <mul>
      <cos>
        <add>
          <time/>
          <const value="1.519343836842933"/>
        </add>
      </cos>
      <cos>
        <mul>
          <segment_ID/>
          <segment_ID/>
        </mul>
      </cos>
    </mul>
  </GenV>
</genome>
