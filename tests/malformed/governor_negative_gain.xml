<!-- expect: line=8 element=drive text="governor_kp and governor_ki must not be negative" -->
<rotorsim name="runup" version="1">
  <simulation><gravity value="0"/><dt value="0.001"/><output_interval value="0.05"/></simulation>
  <part name="stand" parent="ground"><joint type="ground"/></part>
  <rotor name="main" parent="stand" blades="4" direction="ccw">
    <location value="0 0 0"/><radius value="8.18"/><speed value="27"/>
    <initial_azimuth value="0"/>
    <drive mode="engines" engine_mode="flight">
      <gear_ratio value="81.0"/><loss value="0.03"/><accessory_torque value="500"/>
      <governor_kp value="-4"/><governor_ki value="1.5" unit="1/s"/>
      <engine name="e1"><rated_torque value="531"/><rated_turbine_speed value="2188"/><turbine_inertia value="0.6"/><clutch_damping value="30"/></engine>
      <engine name="e2"><rated_torque value="531"/><rated_turbine_speed value="2188"/><turbine_inertia value="0.6"/><clutch_damping value="30"/></engine>
    </drive>
    <controls><theta0 value="2" unit="deg"/></controls>
    <hub><mass value="300"/><polar_inertia value="600"/></hub>
    <hinge type="flap"><offset value="0.38"/></hinge><hinge type="feather"><offset value="0.38"/></hinge>
    <blade><mass value="116.53"/><first_moment value="385.66"/><inertia value="2050.81"/><torsion_inertia value="2.7"/></blade>
    <aerodynamics><airfoil name="lin" form="equation"><lift_slope value="5.73"/><cd0 value="0.01"/><cd2 value="0.3" unit="1/rad^2"/></airfoil>
      <chord value="0.53"/><twist value="-13" unit="deg"/><root_cutout value="0.17"/><stations count="10"/><inflow model="uniform"/></aerodynamics>
  </rotor>
</rotorsim>
