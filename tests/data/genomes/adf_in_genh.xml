<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><add><sin><ADF/></sin><const value="0.5"/></add></GenH>
  <GenV><ADF/></GenV>
</genome>
