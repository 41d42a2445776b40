<!-- expect: line=6 element=location text="expected 3 number(s)" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
  <part name="tail" parent="fuselage"><joint type="rigid"><location value="-5 0"/></joint><mass value="1"/><inertia value="1 1 1"/></part>
</rotorsim>
