<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="1" generation="21" fitness="146.03461452478888" valid="true" heading_deg="63.43532827448351"/>
  <GenH>
    <mul>
      <const value="0.7248412093608834"/>
      <sin>
        <add>
          <mul>
            <const value="1.0013593991849459"/>
            <time/>
          </mul>
          <mul>
            <mul>
              <const value="0.719586630781742"/>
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
      <const value="0.5487156299186366"/>
      <sin>
        <add>
          <add>
            <mul>
              <const value="0.996978295669321"/>
              <time/>
            </mul>
            <mul>
              <mul>
                <const value="0.7202207860551793"/>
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
