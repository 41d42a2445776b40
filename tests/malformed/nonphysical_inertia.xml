<!-- expect: line=6 element=inertia text="triangle inequality" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="100"/>
    <inertia value="1 1 5" unit="kg*m^2"/>
  </part>
</rotorsim>
