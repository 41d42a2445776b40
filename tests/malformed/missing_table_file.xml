<!-- expect: line=12 element=damper text="cannot open table file" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/><mass value="1000"/><inertia value="100 100 100"/>
  </part>
  <rotor name="main" parent="fuselage" blades="2" direction="ccw">
    <location value="0 0 -1"/>
    <radius value="6"/>
    <speed value="30"/>
    <hub><mass value="10"/><polar_inertia value="1"/></hub>
    <hinge type="lag"><offset value="0.3"/>
      <damper file="no_such_table.csv"><arm value="0.2"/></damper>
    </hinge>
    <blade><mass value="20"/><first_moment value="60"/><inertia value="300"/></blade>
  </rotor>
</rotorsim>
