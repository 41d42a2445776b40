<!-- expect: line=3 element=part text="massless" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
  </part>
  <part name="tail" parent="fuselage">
    <joint type="rigid"><location value="-5 0 0"/></joint>
    <mass value="100"/><inertia value="10 10 10"/>
  </part>
</rotorsim>
