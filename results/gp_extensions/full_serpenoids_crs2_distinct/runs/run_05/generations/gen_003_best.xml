<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="5" generation="3" fitness="164.02005074932893" valid="true" heading_deg="76.06709699348657"/>
  <GenH>
    <mul>
      <const value="0.47724359238140707"/>
      <sin>
        <add>
          <mul>
            <const value="0.9656117496115512"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.57379364938614"/>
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
      <const value="0.3488189703071241"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.9656117496115512"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.57379364938614"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.45342018148917224"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
