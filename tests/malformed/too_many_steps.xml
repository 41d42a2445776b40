<!-- expect: line=3 element=simulation text="more than the limit of 1e+09 per run" -->
<rotorsim name="bad" version="1">
  <simulation><dt value="1e-5"/><duration value="1e5"/></simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
</rotorsim>
