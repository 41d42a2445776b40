<!-- expect: line=12 element=aerodynamics text="no <span> covers r/R = 0.600000 .. 0.605000" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
  <rotor name="main" parent="fuselage" blades="2" direction="ccw">
    <location value="0 0 -1"/><radius value="5"/><speed value="30"/>
    <hub><mass value="10"/><polar_inertia value="1"/></hub>
    <hinge type="feather"><offset value="0.2"/></hinge>
    <blade><mass value="20"/><first_moment value="40"/><inertia value="100"/><torsion_inertia value="0.1"/></blade>
    <aerodynamics>
      <airfoil name="a" form="equation"><lift_slope value="5.73"/><cd0 value="0.01"/></airfoil>
      <airfoil name="b" form="equation"><lift_slope value="5.0"/><cd0 value="0.01"/></airfoil>
      <span airfoil="a"><from value="0.2"/><to value="0.6"/></span><span airfoil="b"><from value="0.605"/><to value="1"/></span>
      <chord value="0.3"/><root_cutout value="0.2"/>
    </aerodynamics>
  </rotor>
</rotorsim>
