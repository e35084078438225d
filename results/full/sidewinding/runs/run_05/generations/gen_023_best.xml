<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="23" fitness="57.79173247793105" valid="true" heading_deg="88.7491642705665"/>
  <GenH>
    <add>
      <sin>
        <time/>
      </sin>
      <sin>
        <cos>
          <time/>
        </cos>
      </sin>
    </add>
  </GenH>
  <GenV>
    <mul>
      <cos>
        <time/>
      </cos>
      <cos>
        <div>
          <sin>
            <add>
              <sub>
                <segment_ID/>
                <const value="1.366742574427576"/>
              </sub>
              <div>
                <Pi/>
                <const value="1.5250614374693627"/>
              </div>
            </add>
          </sin>
          <mul>
            <time/>
            <const value="0.641676966375714"/>
          </mul>
        </div>
      </cos>
    </mul>
  </GenV>
</genome>
