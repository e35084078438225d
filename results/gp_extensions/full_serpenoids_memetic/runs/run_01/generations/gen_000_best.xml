<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="0" fitness="132.65238117683717" valid="true" heading_deg="59.85674502680393"/>
  <GenH>
    <mul>
      <const value="0.7251537093608833"/>
      <sin>
        <add>
          <mul>
            <const value="1.003234399184946"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.7233366307817419"/>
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
      <const value="0.5443406299186364"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.996984399184946"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.7202116307817418"/>
                <Pi/>
              </mul>
              <segment_ID/>
            </mul>
          </add>
          <mul>
            <const value="0.5624496740941752"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
