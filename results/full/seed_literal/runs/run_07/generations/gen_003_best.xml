<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="7" generation="3" fitness="45.50685314738937" valid="true" heading_deg="84.36403670459205"/>
  <GenH>
    <div>
      <sin>
        <time/>
      </sin>
      <sin>
        <sin>
          <sin>
            <const value="0.26173224813906915"/>
          </sin>
        </sin>
      </sin>
    </div>
  </GenH>
  <GenV>
    <sin>
      <sin>
        <cos>
          <time/>
        </cos>
      </sin>
    </sin>
  </GenV>
</genome>
