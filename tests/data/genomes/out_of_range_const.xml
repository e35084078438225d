<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><add><sin><time/></sin><const value="3"/></add></GenH>
  <GenV><ADF/></GenV>
</genome>
