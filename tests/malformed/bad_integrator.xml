<!-- expect: line=3 element=simulation text="unknown integrator 'euler'" -->
<rotorsim name="bad" version="1">
  <simulation integrator="euler"/>
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
</rotorsim>
