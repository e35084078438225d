<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><add><sin><time/></sin><const value="0.5"/></add></GenH>
  <GenV><mul><ADF/><cos><segment_ID/></cos></mul></GenH>
</genome>
