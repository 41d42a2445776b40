<!-- expect: line=10 element=airfoil text="needs alpha_unit=" -->
<rotorsim name="bad" version="1">
  <part name="stand" parent="ground"><joint type="ground"/></part>
  <rotor name="main" parent="stand" blades="2" direction="ccw">
    <location value="0 0 0"/><radius value="1.143"/><speed value="130"/>
    <hub><mass value="5"/><polar_inertia value="0.05"/></hub>
    <hinge type="feather"><offset value="0.1143"/></hinge>
    <blade><mass value="2.0"/><first_moment value="1.03"/><inertia value="0.70"/><torsion_inertia value="0.002"/></blade>
    <aerodynamics>
      <airfoil name="naca0012" file="../../models/naca0012_tn3361.csv"/>
      <chord value="0.1905"/>
    </aerodynamics>
  </rotor>
</rotorsim>
