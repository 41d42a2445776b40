<!-- expect: line=7 element=joint text="missing required <axis>" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
  <part name="flap" parent="fuselage">
    <joint type="pin"><location value="1 0 0"/></joint>
    <mass value="1"/><inertia value="1 1 1"/>
  </part>
</rotorsim>
