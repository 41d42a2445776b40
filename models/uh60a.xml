<?xml version="1.0"?>
<!-- UH-60A Black Hawk, the whole aircraft: free fuselage on three wheels, 4-blade fully
     articulated main rotor (coincident flap/lag hinges, feathering bearing, nonlinear lag damper)
     with blade-element aerodynamics and Pitt-Peters inflow, a Bailey-type analytic tail rotor geared to it, two T700-size engines through
     freewheels, flight controls with SAS and attitude/heading holds, airframe aerodynamics with
     rotor wash, the lift-off scenario's settings. Starts on the ground, engines stopped, rotor at
     rest. No trim yet.
     Numbers: J. J. Howlett, UH-60A Black Hawk Engineering Simulation Program, NASA CR-166309
     (1981; the GenHel model), as transcribed in marek-cel/mscsim-docs (CC0), unless stated.
     Body axes x fwd, y right, z down; origin at the 7258 kg CG (SL 9.09 m, WL 6.38 m). -->
<rotorsim name="uh60a" version="1">
  <!-- 540 Hz (9 steps per 60 Hz host frame) with Kutta's third-order method: trim within 0.0001 deg
       and 0.002 % power, and the hover and 60 kt doublets within 0.6 % of an RK4 0.25 ms reference;
       the first published design's 420 Hz misses the hover doublet by 3.3 % (docs/performance.md,
       "The model's own step and integrator"). The engines, flight controls, airframe aerodynamics and
       tail rotor at every 3rd step (180 Hz; the first published design ran its slower modules at 60 Hz):
       trims within 0.0001 deg and 0.002 % power, doublets within 0.8 % of the reference, 11 % fewer
       instructions per second (docs/performance.md, "Multi-rate") -->
  <simulation integrator="kutta3">
    <dt value="0.001851851851851852" unit="s"/>
    <slow_systems divisor="3" systems="engines flight_controls airframe tail_rotor"/>
    <duration value="20" unit="s"/>
    <output_interval value="0.016666666666666666" unit="s"/>
  </simulation>

  <part name="fuselage" kind="body" parent="ground">
    <joint type="free"/>
    <!-- gross mass and inertia at 7258 kg about the aircraft CG (the part frame's origin),
         CR-166309 (mass and inertia data); Ixz: the source's product of inertia +2134 (+sum m x z) is the
         tensor element -2134. The main rotor is parts of its own, so the fuselage part carries the
         gross values less the main rotor (4 x 116.53 kg blades, 300 kg hub) taken as point masses at
         the hub: its mass, the CG offset that keeps the aircraft CG at the origin, and the inertia
         about its own CG follow (parallel-axis theorem). The Bailey tail rotor has no bodies: its
         mass stays in the fuselage. -->
    <mass value="6491.9" unit="kg"/>
    <com value="-0.050 0 0.191" unit="m"/>
    <inertia value="5158 51114 49861 0 -2717 0" unit="kg*m^2"/>
    <!-- on the ground: CG 1.8 m above it (estimate; Jane's and CR-166309 give only wheelbase and track) -->
    <initial>
      <position value="0 0 -1.80" unit="m"/>
    </initial>
    <!-- landing gear: wheelbase 8.82 m, track 2.71 m (Jane's All the World's Aircraft 2004-05,
         CR-166309); the main-gear station (1.3 m ahead of the CG), the contact height and the
         tyre/oleo stiffness and damping are estimates -->
    <!-- main wheels braked (parking brake set for start-up): rolling friction as the side friction -->
    <contact name="left_main" type="wheel"><location value="1.3 -1.355 1.80" unit="m"/>
      <stiffness value="4e5" unit="N/m"/><damping value="4e4" unit="N*s/m"/><friction value="0.6"/>
      <rolling_friction value="0.6"/></contact>
    <contact name="right_main" type="wheel"><location value="1.3 1.355 1.80" unit="m"/>
      <stiffness value="4e5" unit="N/m"/><damping value="4e4" unit="N*s/m"/><friction value="0.6"/>
      <rolling_friction value="0.6"/></contact>
    <contact name="tail_wheel" type="wheel"><location value="-7.52 0 1.80" unit="m"/>
      <stiffness value="2e5" unit="N/m"/><damping value="2e4" unit="N*s/m"/><friction value="0.6"/></contact>
    <!-- Fuselage aerodynamics, CR-166309 tables copied unchanged from the mscsim-docs transcription
         (tex/csv/uh60_aero_fuselage_alfwf.csv, _psiwf.csv), at the aerodynamic reference point
         SL 8.78 / WL 5.94 m (CR-166309; Hilbert, NASA TM-85890). Units: the transcription labels the
         "/q" tables m^2 and m^3, but the magnitudes are CR-166309's ft^2 / ft^3: D/q = 23.58 at
         alpha = 0 read as m^2 would be ~86 kN of drag at 150 kt, more than the aircraft weighs; as
         ft^2 it is 2.19 m^2, a plausible flat-plate area (the transcription converted CR-166309's
         scalar data to SI, apparently not these tables). We read them as ft^2 and ft^3. psiwf is indexed
         by the wind-tunnel yaw angle psi = -beta. The alpha tables cover -90..90 deg: beyond, they are
         mirrored fore and aft (beyond="mirror": y(180 - a) = y(a) for drag, -y(a) for lift and pitching
         moment; our assumption, so that backward flight sees about the forward drag, not the 90 deg
         one); the psi tables cover the whole beta range (-90..90). -->
    <aero_body name="fuselage">
      <location value="0.31 0 0.44" unit="m"/>
      <table coefficient="drag" variable="alpha" file="uh60_aero_fuselage_alfwf.csv" x_unit="deg" y_unit="ft^2" y_column="2" beyond="mirror"/>
      <table coefficient="lift" variable="alpha" file="uh60_aero_fuselage_alfwf.csv" x_unit="deg" y_unit="ft^2" y_column="3" beyond="mirror"/>
      <table coefficient="pitch" variable="alpha" file="uh60_aero_fuselage_alfwf.csv" x_unit="deg" y_unit="ft^3" y_column="4" beyond="mirror"/>
      <table coefficient="side" variable="yaw_angle" file="uh60_aero_fuselage_psiwf.csv" x_unit="deg" y_unit="ft^2" y_column="2"/>
      <table coefficient="roll" variable="yaw_angle" file="uh60_aero_fuselage_psiwf.csv" x_unit="deg" y_unit="ft^3" y_column="3"/>
      <table coefficient="yaw" variable="yaw_angle" file="uh60_aero_fuselage_psiwf.csv" x_unit="deg" y_unit="ft^3" y_column="4"/>
      <table coefficient="drag" variable="yaw_angle" file="uh60_aero_fuselage_psiwf.csv" x_unit="deg" y_unit="ft^2" y_column="5"/>
      <!-- main-rotor wash at the fuselage: EKZWF / EKXWF vs wake skew (CR-166309), column at A1F = 0
           (the tables' dependence on longitudinal flapping is not modelled yet) -->
      <rotor_wash rotor="main">
        <downwash_table file="uh60_fuselage_chipmr_ekzwf.csv" x_unit="deg" y_column="3"/>
        <inplane_table file="uh60_fuselage_chipmr_ekxwf.csv" x_unit="deg" y_column="3"/>
      </rotor_wash>
    </aero_body>
    <!-- Horizontal tail (stabilator) at SL 17.79 / WL 6.20, 4.18 m^2; vertical tail at SL 17.65 /
         WL 6.93, 3.00 m^2 (CR-166309 empennage data). The tables' "C_X" and "C_Z" (so headed in the
         mscsim-docs transcription of CR-166309) are drag (positive) and lift (positive for positive
         alpha); the tail areas as reference areas are our assumption (the transcription states none).
         The fin's C_Y is positive for positive sideslip, i.e. towards
         port (a restoring fin force): entered with scale -1 for body y to starboard. Fuselage interference
         at the tail surfaces, CR-166309 tables copied unchanged from the transcription: dynamic-pressure
         ratio QH1QWF vs alpha and fuselage downwash angle at the tailplane, ratio QP3QWF vs beta and
         fuselage sidewash angle at the fin, indexed by the surface's own flow angles (GenHel indexes
         them by the fuselage's; our approximation); alpha' = alpha - downwash, beta' = beta -
         sidewash (the sidewash sign is not stated: our reading); the ratios are held at their +/-30
         deg end values beyond. -->
    <aero_body name="tailplane">
      <location value="-8.70 0 0.18" unit="m"/>
      <reference_area value="4.18" unit="m^2"/>
      <table coefficient="drag" variable="alpha" file="uh60_aero_stab_h.csv" x_unit="deg" y_column="2"/>
      <table coefficient="lift" variable="alpha" file="uh60_aero_stab_h.csv" x_unit="deg" y_column="3"/>
      <!-- main-rotor wash at the tailplane: EKZH1 / EKXH1 vs wake skew (CR-166309), A1F = 0 column -->
      <rotor_wash rotor="main">
        <downwash_table file="uh60_stab_h_mr_downwash.csv" x_unit="deg" y_column="3"/>
        <inplane_table file="uh60_stab_h_mr_inplane.csv" x_unit="deg" y_column="3"/>
      </rotor_wash>
      <interference>
        <dynamic_pressure_ratio variable="alpha" file="uh60_stab_h_press_loss.csv" x_unit="deg"/>
        <downwash_angle file="uh60_stab_h_f_downwash.csv" x_unit="deg" y_unit="deg"/>
      </interference>
    </aero_body>
    <aero_body name="fin">
      <location value="-8.56 0 -0.55" unit="m"/>
      <reference_area value="3.00" unit="m^2"/>
      <table coefficient="drag" variable="beta" file="uh60_aero_stab_v.csv" x_unit="deg" y_column="2"/>
      <table coefficient="side" variable="beta" file="uh60_aero_stab_v.csv" x_unit="deg" y_column="3" scale="-1"/>
      <interference>
        <dynamic_pressure_ratio variable="beta" file="uh60_stab_v_press_loss.csv" x_unit="deg"/>
        <sidewash_angle file="uh60_stab_v_f_sidewash.csv" x_unit="deg" y_unit="deg"/>
      </interference>
    </aero_body>
  </part>

  <rotor name="main" parent="fuselage" blades="4" direction="ccw">
    <!-- hub SL 8.67 / WL 8.00 (US Army Maintenance Manual TM 1-1520-237-23-1), about the CG -->
    <location value="0.42 0 -1.62" unit="m"/>
    <!-- 3 deg (CR-166309), direction not stated in the mscsim-docs transcription: read as forward -->
    <shaft_tilt value="3" unit="deg"/>
    <radius value="8.18" unit="m"/>
    <speed value="27" unit="rad/s"/>
    <!-- two T700-GE-700 size engines: 1163 kW at 20 900 rpm = 2188 rad/s -> 531 N m each (Jane's All
         the World's Aircraft, 1984-85 and 2004-05 editions); gear ratio 2188/27 = 81.0; engine dynamics,
         losses, clutch and governor values are estimates.
         T700-GE-700 limits (TurboshaftDrive.cpp: corrected parameters, delta = p/p0, theta = T/T0):
         intermediate rated power (IRP, 30 min) 1210 kW (1622 shp) at sea level ISA, 100 % Np (Jane's All
         the World's Aircraft; General Electric's T700-GE-700 rating), as the corrected power limit
         max_power_sea_level: P_max = 1210 kW delta sqrt(theta), e.g. 735 kW at 4000 m ISA+25. 100 % Ng
         (44 700 rpm) is the rated_torque point; the gas-generator speed limit 102.2 % Ng (max_ng, the
         continuous limit of the UH-60 operator's manual, TM 1-1520-237-10, ch. 5; not checked for the
         -700's edition: estimate) and the corrected-speed limit (max_corrected_ng, the same 1.022: estimate,
         above the 1.017 at which IRP is reached, so that IRP binds at and below ISA and max_ng on hot days).
         Clutch damping 30 N m s/rad: an engaged freewheel slips 17.7 rad/s (0.8 %) at rated torque;
         a stiffer one is faster than the 1 ms step can follow (see the hub below) -->
    <drive mode="engines" engine_mode="flight" engine_start="stopped">
      <gear_ratio value="81.0"/><loss value="0.03"/><accessory_torque value="500" unit="N*m"/>
      <governor_kp value="4"/><governor_ki value="1.5" unit="1/s"/>
      <!-- collective anticipator (estimate): the fuel the hover needs over flat pitch, 0.37 -> 0.76 over
           9.9 -> 17.4 deg (measured without it), from the collective's low stop -->
      <governor_collective_gain value="3.0" unit="1/rad"/><governor_collective_reference value="9.9" unit="deg"/>
      <engine name="e1"><rated_torque value="531" unit="N*m"/><rated_turbine_speed value="2188" unit="rad/s"/>
        <turbine_inertia value="0.6" unit="kg*m^2"/><clutch_damping value="30" unit="N*m*s/rad"/>
        <max_ng value="1.022"/><max_corrected_ng value="1.022"/><max_power_sea_level value="1210" unit="kW"/></engine>
      <engine name="e2"><rated_torque value="531" unit="N*m"/><rated_turbine_speed value="2188" unit="rad/s"/>
        <turbine_inertia value="0.6" unit="kg*m^2"/><clutch_damping value="30" unit="N*m*s/rad"/>
        <max_ng value="1.022"/><max_corrected_ng value="1.022"/><max_power_sea_level value="1210" unit="kW"/></engine>
    </drive>
    <!-- hub mass and inertia are not in CR-166309 as transcribed: engineering estimate. The polar
         inertia is the hub's plus the main transmission's rotating parts referred to the rotor
         shaft (~6 % of the rotor's 9.8e3 kg m^2). The bare hub (~60 kg m^2) under the lag
         dampers, freewheels and tail shaft makes couplings too fast for a 1 ms step: the
         simulation warns, and the work-energy balance fails (docs/verification.md). -->
    <hub>
      <mass value="300" unit="kg"/>
      <polar_inertia value="600" unit="kg*m^2"/>
    </hub>
    <!-- coincident flap and lag hinges at e = 0.38 m (CR-166309), pitch bearing at the same point -->
    <hinge type="flap">
      <offset value="0.38" unit="m"/>
      <stops>
        <lower value="-6" unit="deg"/>   <!-- droop stop: estimate -->
        <upper value="25" unit="deg"/>
        <stiffness value="1e6" unit="N*m/rad"/>
        <damping value="1e3" unit="N*m*s/rad"/>
      </stops>
    </hinge>
    <hinge type="lag">
      <offset value="0.38" unit="m"/>
      <!-- lag stops (estimate): at rest the blades have no centrifugal stiffening -->
      <stops>
        <lower value="-15" unit="deg"/><upper value="15" unit="deg"/>
        <stiffness value="2e5" unit="N*m/rad"/><damping value="2e3" unit="N*m*s/rad"/>
      </stops>
      <!-- lag damper force vs stroke rate, CR-166309 (uh60_main_rotor_fldmr.csv,
           odd-extended to negative rates). The lever arm is not in CR-166309
           as transcribed: 0.2 m is an estimate. -->
      <damper file="uh60_main_rotor_fldmr.csv" x_unit="m/s" y_unit="N">
        <arm value="0.2" unit="m"/>
      </damper>
    </hinge>
    <hinge type="feather">
      <offset value="0.38" unit="m"/>
    </hinge>
    <!-- one rigid blade; m, S, I about the flap hinge from CR-166309 (main-rotor blade data).
         Lag inertia taken equal to flap inertia; torsion inertia is an estimate
         (~ m c^2 / 12 x 0.5 for c = 0.53 m). -->
    <blade segments="1">
      <mass value="116.53" unit="kg"/>
      <first_moment value="385.66" unit="kg*m"/>
      <inertia value="2050.81" unit="kg*m^2"/>
      <torsion_inertia value="2.7" unit="kg*m^2"/>
    </blade>
    <!-- Blade-element aerodynamics. Chord 0.53 m, SC1095 everywhere (the SC1094 R8 mid-span
         section has no coefficient tables in the CR-166309 transcription: SC1095 stands in for it),
         twist table TWSTMR, tip lift-loss factor BTLMR = 0.97 (all CR-166309). Root cut-out
         0.17 R: inboard end of the airfoil span (blade layout of Totah, NASA TM-103985). 10 stations
         of equal annulus area with a 5 % R tip element; Pitt-Peters inflow. -->
    <aerodynamics>
      <airfoil name="sc1095" file="sc1095_cr166309.csv" alpha_unit="deg"/>
      <chord value="0.53" unit="m"/>
      <twist_table file="uh60_main_rotor_twstmr.csv" x_unit="1" y_unit="deg"/>
      <root_cutout value="0.17"/>
      <stations count="10" distribution="equal_annulus"><tip_width value="0.05"/></stations>
      <tip_loss model="factor"><factor value="0.97"/></tip_loss>
      <inflow model="pitt_peters"/>
    </aerodynamics>
  </rotor>

  <!-- tail rotor (CR-166309; the 20 deg cant from the Operator's Manual TM 1-1520-237-10) as a
       Bailey-type analytic rotor (NLR, Real-time helicopter simulation using the blade element method,
       4.2.4, after Bailey, NACA Report 716; aero/BaileyRotor.h):
       R 1.675 m, 4 blades, chord 0.25 m, twist -18 deg, tip-loss factor 0.92, 124.62 rad/s (gear ratio
       4.6156 to the main rotor), hub at SL 18.59 / BL 0.36 / WL 8.25; thrust to starboard, canted 20 deg
       (thrust tilted upwards). Section: SC1095 at Mach 0.5 (the 0.75 R Mach in hover) from
       sc1095_cr166309.csv: lift slope (0.53 + 0.44) / 8 deg = 6.9 /rad, cd0 0.008 (its zero-lift angle,
       -0.4 deg, is not represented). Not in CR-166309 as transcribed (assumptions, as in
       models/uh60a_bladed_tail.xml): rotation direction, flap hinge at the centre, delta-3 35 deg,
       blade flap inertia 4.2 kg m^2 and rotor polar inertia 17.3 kg m^2 (4 x 4.2 + hub 0.5); fin
       blockage 5 % in hover falling to 0 at 25 m/s (estimate for a tractor tail rotor); main-rotor wake
       at the tail rotor by the geometric skewed cylinder, factor 1 inside. -->
  <bailey_rotor name="tail" parent="fuselage" blades="4" direction="ccw">
    <location value="-9.50 0.36 -1.87" unit="m"/>
    <hub_orientation value="-90 0 -20" unit="deg"/>
    <radius value="1.675" unit="m"/>
    <speed value="124.62" unit="rad/s"/>
    <drive mode="geared" rotor="main"><gear_ratio value="4.6156"/></drive>
    <polar_inertia value="17.3" unit="kg*m^2"/>
    <chord value="0.25" unit="m"/>
    <twist value="-18" unit="deg"/>
    <lift_slope value="6.9" unit="1/rad"/>
    <profile_drag value="0.008"/>
    <tip_loss value="0.92"/>
    <blade_flap_inertia value="4.2" unit="kg*m^2"/>
    <delta3 value="35" unit="deg"/>
    <blockage><hover value="0.05"/><vanish_speed value="25" unit="m/s"/></blockage>
    <rotor_wash rotor="main"/>
  </bailey_rotor>

  <!-- flight controls: UH-60A control ranges (CR-166309); SAS gains and actuator values are estimates -->
  <flight_controls rotor="main" tail_rotor="tail" preset="uh60a">
    <sas><kp value="0.05" unit="s"/><kq value="0.05" unit="s"/><kr value="0.1" unit="s"/>
      <kphi value="0.5"/><ktheta value="0.5"/><kpsi value="1.0"/><authority value="10" unit="deg"/></sas>
    <cas><collective_to_tail value="0.4"/></cas>
    <actuators><time_constant value="0.05" unit="s"/><rate_limit value="60" unit="deg/s"/></actuators>
    <pilot><collective value="0"/></pilot>
  </flight_controls>

  <!-- automatic stabilator on the tailplane (the UH-60A's all-moving horizontal tail): incidence, trailing
       edge down positive, scheduled with equivalent airspeed, collective, pitch rate and lateral
       acceleration as in GenHel's stabilator control system (J. J. Howlett, UH-60A Black Hawk Engineering
       Simulation Program, NASA CR-166309, 1981; the operating modes also in the operator's manual
       TM 1-1520-237-10: near 40 deg trailing edge down at low speed, trailing edge up with speed). GenHel's
       schedule in its own units (V_e kt, collective C % of lever travel, q deg/s, a_y g):
         i = 42 - P50 (0.67 + 0.003286 max(0, 70 - C)) - 0.1119 clamp(V_e - 80, 0, 67) + 0.16 q
             - 0.0433 clamp(V_e - 30, 0, 30) clamp(a_y, -0.13, 0.13),  P50 = clamp(V_e - 30, 0, 50),
         limited to -8 .. +39 deg.
       Our reading of the report's block diagram as reproduced in GenHel-derived models, not checked
       against the report's figure itself: treat the constants as estimates. Written here as tables over
       0, 30, 60, 80, 147 kt: base = 42 - 0.67 P50 - 0.1119 clamp(V_e - 80, 0, 67); collective gain 0.3286 P50
       deg per unit lever below 0.70; the lateral-acceleration term taken as zero below 30 kt (the
       formula's clamp at 0 is ours). Collective: the main rotor's theta0 over the flight controls' range
       (9.9 .. 25.9 deg, CR-166309), which is the lever position GenHel reads. Actuator: time constant
       0.1 s and rate limit 10 deg/s are estimates (not in the sources as read). -->
  <stabilator surface="tailplane" rotor="main">
    <airspeed value="0 30 60 80 147" unit="kt"/>
    <base value="42 42 21.9 8.5 1.0027" unit="deg"/>
    <collective_gain value="0 0 9.858 16.43 16.43" unit="deg"/>
    <collective_reference value="0.70"/>
    <pitch_rate_gain value="0.16" unit="s"/>
    <lateral_acceleration_gain value="0 0 -0.13246 -0.13246 -0.13246" unit="deg*s^2/m"/>
    <lateral_acceleration_limit value="1.2749" unit="m/s^2"/>
    <lower_limit value="-8" unit="deg"/><upper_limit value="39" unit="deg"/>
    <time_constant value="0.1" unit="s"/><rate_limit value="10" unit="deg/s"/>
  </stabilator>

  <!-- the lift-off scenario (rotorsim liftoff, docs/scenarios.md): hover out of ground effect
       (hub 21.6 m above the ground, h/R = 2.6); the pilot's outer-loop gains are ours -->
  <liftoff>
    <ground_idle_time value="10" unit="s"/>
    <collective_rate value="0.05" unit="1/s"/>
    <hover_height value="20" unit="m"/>
    <climb_rate value="1" unit="m/s"/>
    <k_height value="0.02" unit="1/m"/><k_climb_rate value="0.05" unit="s/m"/><k_height_integral value="0.004" unit="1/m/s"/>
    <k_trim_attitude value="0.5" unit="1/rad/s"/><k_trim_heading value="0.5" unit="1/rad/s"/>
    <k_velocity value="0.04" unit="rad*s/m"/><k_velocity_integral value="0.004" unit="rad/m"/>
  </liftoff>
</rotorsim>
