<!-- expect: line=2 element=rotorsim text="a model name has at most 100 letters" -->
<rotorsim name="../../x" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
</rotorsim>
