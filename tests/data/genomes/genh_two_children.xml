<?xml version="1.0" encoding="UTF-8"?>
<genome>
  <GenH><time/><Pi/></GenH>
  <GenV><ADF/></GenV>
</genome>
