<!-- expect: line=3 element=part text="has mass but no <inertia>" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/>
  </part>
</rotorsim>
