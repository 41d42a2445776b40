<!-- expect: line=7 element=part text="duplicate part name 'tail'" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="100"/><inertia value="10 10 10"/>
  </part>
  <part name="tail" parent="fuselage"><joint type="rigid"/><mass value="1"/><inertia value="1 1 1"/></part>
  <part name="tail" parent="fuselage"><joint type="rigid"/><mass value="1"/><inertia value="1 1 1"/></part>
</rotorsim>
