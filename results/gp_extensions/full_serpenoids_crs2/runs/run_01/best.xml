<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="19" fitness="141.3285592883787" valid="true" heading_deg="73.24096756907447"/>
  <GenH>
    <mul>
      <const value="0.7126537093608833"/>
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
            <const value="0.41957622670900135"/>
            <Pi/>
          </mul>
        </add>
      </sin>
    </mul>
  </GenV>
</genome>
