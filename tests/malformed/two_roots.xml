<!-- expect: line=6 element=part text="a second root part" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
  <part name="other" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
</rotorsim>
