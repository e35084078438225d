<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="22" fitness="52.97770194301568" valid="true" heading_deg="5.329413358157382"/>
  <GenH>
    <cos>
      <sub>
        <mul>
          <add>
            <const value="1.2757914192948983"/>
            <segment_ID/>
          </add>
          <mul>
            <Pi/>
            <const value="0.8012161129732946"/>
          </mul>
        </mul>
        <sub>
          <const value="0.503426770670746"/>
          <time/>
        </sub>
      </sub>
    </cos>
  </GenH>
  <GenV>
    <sub>
      <sin>
        <div>
          <cos>
            <time/>
          </cos>
          <mul>
            <const value="0.7158301811818555"/>
            <const value="0.39026591712321346"/>
          </mul>
        </div>
      </sin>
      <mul>
        <div>
          <cos>
            <time/>
          </cos>
          <sub>
            <add>
              <mul>
                <time/>
                <const value="0.6366661862506056"/>
              </mul>
              <Pi/>
            </add>
            <mul>
              <Pi/>
              <const value="0.5593923599275894"/>
            </mul>
          </sub>
        </div>
        <const value="1.0012779997174317"/>
      </mul>
    </sub>
  </GenV>
</genome>
