<!-- expect: line=3 element=simulation text="needs one of rotorsim's own integrators (rk4, kutta3, rk3x, heun2, ros2), not rkmerson" -->
<rotorsim name="bad" version="1">
  <simulation integrator="rkmerson">
    <dt value="0.002" unit="s"/>
    <slow_systems divisor="4" systems="engines"/>
  </simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
</rotorsim>
