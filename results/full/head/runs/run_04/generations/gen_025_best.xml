<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="25" fitness="68.90744379224738" valid="true" heading_deg="3.2270814855634455"/>
  <GenH>
    <sub>
      <sub>
        <Pi/>
        <time/>
      </sub>
      <time/>
    </sub>
  </GenH>
  <GenV>
    <mul>
      <mul>
        <mul>
          <sin>
            <mul>
              <sin>
                <Pi/>
              </sin>
              <sin>
                <const value="1.5738677090770015"/>
              </sin>
            </mul>
          </sin>
          <sin>
            <const value="1.5738677090770015"/>
          </sin>
        </mul>
        <sin>
          <const value="1.5738677090770015"/>
        </sin>
      </mul>
      <cos>
        <div>
          <mul>
            <Pi/>
            <const value="0.5912995088304938"/>
          </mul>
          <Pi/>
        </div>
      </cos>
    </mul>
  </GenV>
</genome>
