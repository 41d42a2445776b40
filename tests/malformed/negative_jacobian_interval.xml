<!-- expect: line=3 element=simulation text="jacobian_interval must not be negative" -->
<rotorsim name="bad" version="1">
  <simulation integrator="ros2">
    <jacobian_interval value="-0.1" unit="s"/>
  </simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
</rotorsim>
