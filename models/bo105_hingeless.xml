<?xml version="1.0"?>
<!-- Bo105: free fuselage with a 4-blade hingeless main rotor with blade-element aerodynamics, each blade a
     feathering bearing followed by 10 rigid segments joined by flap and lag
     spring hinges (elastic blade standing in for the hingeless flexure).
     Data: Padfield, Helicopter Flight Dynamics, 2nd ed., 2007 (Bo105, app. 4B), as transcribed in
     the HEROES MATLAB code (Musero45/TFG, rigidBo105.m; GPL-3.0 source, figures only).
     R = 4.91 m, Omega = 44.4 rad/s, 4 blades, m_b = 40.2 kg, I_beta = 231.7 kg m^2,
     I_theta = 7 kg m^2; fuselage 2200 kg, Ixx 1433, Iyy 4973, Izz 4099, Ixz 660
     (sign convention not stated in the source: taken as +sum m x z, i.e. the
     tensor element -660); hub 1.48 m above the reference point, shaft tilted 3 deg
     forward (HEROES rigidBo105.m). Direction ccw as in Padfield's equations (HEROES
     does not state it).
     Structure chosen here (not source data): blade root clamp at r = 0.3 m;
     mass per length tapers linearly 14.81 -> 2.64 kg/m so that the blade mass
     (40.2 kg) and I_beta about the shaft (231.7 kg m^2) both match the data;
     uniform EI_flap = 3.0e4 N m^2 puts the first rotating flap frequency near
     Padfield's lambda_beta = 1.117/rev; EI_lag = 1.4e5 N m^2 puts the first lag
     mode near 0.65/rev (soft in-plane). Stiffness-proportional damping 1e-3 s.
     The step is limited by the highest segment flap mode, overdamped by the structural damping, whose
     eigenvalue sits on the negative real axis (docs/performance.md, "Scaling"): RK4 (interval 2.785
     there) keeps its blade states bounded to 0.625 ms and not at 0.8 ms; rk3x, a four-stage
     third-order method with the interval 6.0 on that axis, to 1.5 ms and not at 1.6 ms (the linear
     blade model predicts 1.56 ms). The model runs rk3x at 1/840 s (14 steps per 60 Hz frame, 1.19 ms,
     3.0 deg of azimuth per step), 0.76 of that limit, at half RK4's evaluations per second
     (docs/performance.md, "The elastic rotor at rk3x"). -->
<rotorsim name="bo105_hingeless" version="1">
  <simulation integrator="rk3x">
    <dt value="0.0011904761904761906" unit="s"/>
    <duration value="3" unit="s"/>
    <output_interval value="0.01" unit="s"/>
  </simulation>
  <part name="fuselage" kind="body" parent="ground">
    <joint type="free"/>
    <mass value="2200" unit="kg"/>
    <inertia value="1433 4973 4099 0 -660 0" unit="kg*m^2"/>
    <initial><position value="0 0 -100" unit="m"/></initial>
  </part>
  <rotor name="main" parent="fuselage" blades="4" direction="ccw">
    <location value="0.0774 0 -1.478" unit="m"/>
    <shaft_tilt value="3" unit="deg"/>
    <radius value="4.91" unit="m"/>
    <speed value="44.4" unit="rad/s"/>
    <drive mode="governor">
      <gain value="2e4" unit="N*m*s/rad"/>
      <max_torque value="2e4" unit="N*m"/>
    </drive>
    <controls>
      <theta0 value="8" unit="deg"/>
    </controls>
    <hub>
      <mass value="80" unit="kg"/>       <!-- estimate -->
      <polar_inertia value="6" unit="kg*m^2"/>
    </hub>
    <hinge type="feather">
      <offset value="0.3" unit="m"/>
    </hinge>
    <blade segments="10" elastic="flap lag">
      <structural_damping value="0.001" unit="s"/>
      <properties r_unit="m" mass_unit="kg/m" ei_unit="N*m^2" inertia_unit="kg*m">
        <!-- i_torsion: I_theta = 7 kg m^2 spread over the 4.61 m span -->
        <station r="0.3"  mass="14.8052" ei_flap="3.0e4" ei_lag="1.4e5" i_torsion="1.5184"/>
        <station r="4.91" mass="2.6351"  ei_flap="3.0e4" ei_lag="1.4e5" i_torsion="1.5184"/>
      </properties>
    </blade>
    <!-- Blade-element aerodynamics: chord 0.27 m, linear twist -0.14 rad (-8.02 deg) (HEROES
         rigidBo105.m), NACA 0012 sections as in the HEROES blade-element variant
         (rigidNLPadfieldBo105.m; table from NACA TN-3361). Aerodynamic root 0.15 R is our assumption
         (hub and flexure inboard). Prandtl tip loss, 10 stations (one per segment), Pitt-Peters inflow. -->
    <aerodynamics>
      <airfoil name="naca0012" file="naca0012_tn3361.csv" alpha_unit="deg"/>
      <chord value="0.27" unit="m"/>
      <twist value="-0.14" unit="rad"/>
      <root_cutout value="0.15"/>
      <stations count="10"/>
      <tip_loss model="prandtl"/>
      <inflow model="pitt_peters"/>
    </aerodynamics>
  </rotor>
</rotorsim>
