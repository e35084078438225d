<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="0" fitness="111.70263795779698" valid="true" heading_deg="65.74171066786278"/>
  <GenH>
    <mul>
      <const value="0.7126537093608833"/>
      <sin>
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
      </sin>
    </mul>
  </GenH>
  <GenV>
    <mul>
      <const value="0.5146531299186364"/>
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
