<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="5" fitness="68.00167718681706" valid="true" heading_deg="70.56603096185802"/>
  <GenH>
    <add>
      <cos>
        <add>
          <mul>
            <cos>
              <const value="0.09711247528316047"/>
            </cos>
            <add>
              <time/>
              <Pi/>
            </add>
          </mul>
          <sin>
            <cos>
              <const value="0.9018714874765199"/>
            </cos>
          </sin>
        </add>
      </cos>
      <div>
        <add>
          <segment_ID/>
          <const value="1.246453574877884"/>
        </add>
        <add>
          <time/>
          <Pi/>
        </add>
      </div>
    </add>
  </GenH>
  <GenV>
    <cos>
      <add>
        <cos>
          <Pi/>
        </cos>
        <sub>
          <time/>
          <segment_ID/>
        </sub>
      </add>
    </cos>
  </GenV>
</genome>
