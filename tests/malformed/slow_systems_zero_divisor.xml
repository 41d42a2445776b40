<!-- expect: line=5 element=slow_systems text="divisor must be a whole number of model steps from 1 to 1000" -->
<rotorsim name="bad" version="1">
  <simulation integrator="kutta3">
    <dt value="0.002" unit="s"/>
    <slow_systems divisor="0" systems="flight_controls"/>
  </simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
</rotorsim>
