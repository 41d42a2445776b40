<!-- expect: line=5 element=mass text="a nonzero value below 1e-30 is no physical quantity" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="5e-324"/><inertia value="100 100 100"/>
  </part>
</rotorsim>
