<!-- expect: line=7 element=part text="massless terminal body" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="100"/><inertia value="10 10 10"/>
  </part>
  <part name="antenna" parent="fuselage">
    <joint type="pin"><axis value="0 1 0"/></joint>
  </part>
</rotorsim>
