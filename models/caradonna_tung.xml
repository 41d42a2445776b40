<?xml version="1.0"?>
<!-- Caradonna-Tung model rotor on a test stand (NASA TM-81232, 1981): 2 blades, NACA 0012,
     untwisted, rectangular, R = 1.143 m, chord 0.1905 m, 1250 rpm, hover.
     Measured CT = 0.00213, 0.00459, 0.00796 at 5, 8 and 12 deg collective (as quoted in the issue).
     Assumptions (not in the data quoted): aerodynamic root cut-out at 0.2 R; rigid blades on a
     feathering bearing at 0.1 R; blade mass and inertia are placeholders (the stand holds the hub,
     the blades do not flap). Airfoil: NACA 0012 from NACA TN-3361 (single Mach column). -->
<rotorsim name="caradonna_tung" version="1">
  <simulation><dt value="0.0002" unit="s"/><gravity value="0"/></simulation>
  <part name="stand" parent="ground"><joint type="ground"/></part>
  <rotor name="main" parent="stand" blades="2" direction="ccw">
    <location value="0 0 0" unit="m"/>
    <radius value="1.143" unit="m"/>
    <speed value="1250" unit="rpm"/>
    <drive mode="prescribed"/>
    <controls><theta0 value="8" unit="deg"/></controls>
    <swashplate mode="constraint"/>
    <hub><mass value="5" unit="kg"/><polar_inertia value="0.05" unit="kg*m^2"/></hub>
    <hinge type="feather"><offset value="0.1143" unit="m"/></hinge>
    <blade>
      <mass value="2.0" unit="kg"/><first_moment value="1.03" unit="kg*m"/>
      <inertia value="0.70" unit="kg*m^2"/><torsion_inertia value="0.002" unit="kg*m^2"/>
    </blade>
    <aerodynamics>
      <airfoil name="naca0012" file="naca0012_tn3361.csv" alpha_unit="deg"/>
      <chord value="0.1905" unit="m"/>
      <root_cutout value="0.2"/>
      <stations count="20" distribution="uniform"/>
      <tip_loss model="prandtl"/>
      <inflow model="uniform"/>
    </aerodynamics>
  </rotor>
</rotorsim>
