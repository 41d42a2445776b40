<!-- expect: line=8 element=contact text="duplicate contact name 'skid'" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
    <contact name="skid" type="skid"><location value="1 0 1"/>
      <stiffness value="1e5"/><damping value="5e3"/></contact>
    <contact name="skid" type="skid"><location value="-1 0 1"/>
      <stiffness value="1e5"/><damping value="5e3"/></contact>
  </part>
</rotorsim>
