<!-- expect: line=3 element=simulation text="gravity must not be negative" -->
<rotorsim name="bad" version="1">
  <simulation><gravity value="-9.81"/></simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
</rotorsim>
