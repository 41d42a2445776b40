<!-- expect: line=4 element=slow_systems text="unknown slow system 'gear'" -->
<rotorsim name="bad" version="1">
  <simulation integrator="rk4">
    <slow_systems divisor="9" systems="engines gear"/>
  </simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
</rotorsim>
