<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><add><sin><time/></sin><const value="NaN"/></add></GenH>
  <GenV><ADF/></GenV>
</genome>
