<!-- expect: line=3 element=simulation text="dt (1 s) is longer than the duration (0.5 s)" -->
<rotorsim name="bad" version="1">
  <simulation><dt value="1000" unit="ms"/><duration value="κκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκκ0.5"/></simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
</rotorsim>
