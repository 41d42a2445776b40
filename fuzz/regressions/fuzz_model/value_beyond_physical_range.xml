<!-- expect: line=6 element=inertia text="beyond the physical range of a moment of inertia" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/>
    <inertia value="1e300 1e300 1e300 1e300 1e300 1e300"/>
  </part>
</rotorsim>
