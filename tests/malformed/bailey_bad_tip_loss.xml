<!-- expect: line=12 element=bailey_rotor text="tip_loss must be in (0, 1]" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
  <rotor name="main" parent="fuselage" blades="2" direction="ccw">
    <location value="0 0 -1"/><radius value="5"/><speed value="30"/>
    <hub><mass value="10"/><polar_inertia value="1"/></hub>
    <blade><mass value="20"/><first_moment value="40"/><inertia value="100"/></blade>
  </rotor>
  <bailey_rotor name="tail" parent="fuselage" blades="2" direction="cw">
    <location value="-6 0 -1"/><hub_orientation value="-90 0 0" unit="deg"/>
    <radius value="1"/><speed value="200"/>
    <drive mode="geared" rotor="main"><gear_ratio value="6.67"/></drive>
    <polar_inertia value="1"/><chord value="0.2"/><lift_slope value="5.7"/><profile_drag value="0.01"/>
    <blade_flap_inertia value="0.5"/><tip_loss value="1.2"/>
  </bailey_rotor>
</rotorsim>
