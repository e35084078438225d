<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <meta seed="4" generation="23" fitness="68.9041747350434" valid="true" heading_deg="1.0341161085323003"/>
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
        <sin>
          <Pi/>
        </sin>
        <sin>
          <const value="1.5738677090770015"/>
        </sin>
      </mul>
      <cos>
        <div>
          <mul>
            <Pi/>
            <cos>
              <cos>
                <Pi/>
              </cos>
            </cos>
          </mul>
          <Pi/>
        </div>
      </cos>
    </mul>
  </GenV>
</genome>
