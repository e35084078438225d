<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="3" generation="1" fitness="6.197759985271818" valid="true" heading_deg="16.655479791105993"/>
  <GenH>
    <cos>
      <div>
        <cos>
          <div>
            <Pi/>
            <const value="1.3837389697878295"/>
          </div>
        </cos>
        <sin>
          <sub>
            <segment_ID/>
            <time/>
          </sub>
        </sin>
      </div>
    </cos>
  </GenH>
  <GenV>
    <cos>
      <sub>
        <add>
          <sub>
            <time/>
            <const value="0.47445098198056934"/>
          </sub>
          <div>
            <ADF/>
            <ADF/>
          </div>
        </add>
        <add>
          <add>
            <time/>
            <const value="1.0602672748190036"/>
          </add>
          <div>
            <const value="0.3415123144063108"/>
            <segment_ID/>
          </div>
        </add>
      </sub>
    </cos>
  </GenV>
</genome>
