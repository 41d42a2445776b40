<?xml version="1.0"?>
<!-- An instructor station's view of a running rotor (docs/adapters.md): the UH-60A main rotor on its
     test stand of examples/plugins/blade_damage/uh60a_stand.xml (NASA CR-166309 data; tunnel 40 m/s,
     shaft tilted forward 4 deg, 27 rad/s), with the blade-damage extension (libblade_damage.so from
     ROTORSIM_PLUGIN_PATH) armed but not timed: the tip of blade 1 goes when an instructor writes
     MALF_TIPLOSS (severity 0..1) into the shared memory /rotorsim_instructor, or types
     "malf blade_tip_loss 1" on the console. The collective is read from COLLECTIVE; rotor speed,
     thrust, the collective in effect and the applied severity are published every frame.
       build/rotorsim run examples/adapters/uh60a_instructor.xml --realtime --duration 60
       /usr/bin/python3 scripts/rotorsim_shm.py --name /rotorsim_instructor set MALF_TIPLOSS=1 -->
<rotorsim name="uh60a_instructor" version="1">
  <plugin file="libblade_damage.so"/>
  <simulation integrator="rk4">
    <dt value="0.001" unit="s"/>
    <duration value="60" unit="s"/>
    <gravity value="0" unit="m/s^2"/>
  </simulation>
  <atmosphere>
    <wind value="-40 0 0" unit="m/s"/>
  </atmosphere>
  <part name="stand" parent="ground">
    <joint type="ground"/>
  </part>
  <rotor name="main" parent="stand" blades="4" direction="ccw">
    <location value="0 0 0" unit="m"/>
    <shaft_tilt value="4" unit="deg"/>
    <radius value="8.18" unit="m"/>
    <speed value="27" unit="rad/s"/>
    <drive mode="prescribed"/>
    <controls><theta0 value="12" unit="deg"/></controls>
    <hub>
      <mass value="300" unit="kg"/>
      <polar_inertia value="600" unit="kg*m^2"/>
    </hub>
    <hinge type="flap"><offset value="0.38" unit="m"/></hinge>
    <hinge type="lag">
      <offset value="0.38" unit="m"/>
      <damper file="../host_sim/uh60_main_rotor_fldmr.csv" x_unit="m/s" y_unit="N"><arm value="0.2" unit="m"/></damper>
    </hinge>
    <hinge type="feather"><offset value="0.38" unit="m"/></hinge>
    <blade segments="1">
      <mass value="116.53" unit="kg"/>
      <first_moment value="385.66" unit="kg*m"/>
      <inertia value="2050.81" unit="kg*m^2"/>
      <torsion_inertia value="2.7" unit="kg*m^2"/>
    </blade>
    <aerodynamics>
      <airfoil name="sc1095" file="../host_sim/sc1095_cr166309.csv" alpha_unit="deg"/>
      <chord value="0.53" unit="m"/>
      <twist_table file="../host_sim/uh60_main_rotor_twstmr.csv" x_unit="1" y_unit="deg"/>
      <root_cutout value="0.17"/>
      <stations count="10" distribution="equal_annulus"><tip_width value="0.05"/></stations>
      <tip_loss model="factor"><factor value="0.97"/></tip_loss>
      <inflow model="pitt_peters"/>
    </aerodynamics>
    <blade_damage blade="1">
      <break_radius value="0.9"/>
      <mass_per_length value="12" unit="kg/m"/>
    </blade_damage>
  </rotor>
  <shared_memory name="/rotorsim_instructor">
    <read variable="MALF_TIPLOSS" property="malfunction/blade_tip_loss" type="f64"/>
    <read variable="COLLECTIVE" property="rotor/main/theta0_rad" type="f64"/>
    <publish variable="ROTOR_SPEED" property="rotor/main/omega_rad_s" type="f64"/>
    <publish variable="THRUST" property="rotor/main/thrust_N" type="f64"/>
    <publish variable="THETA0" property="rotor/main/theta0_rad" type="f64"/>
    <publish variable="TIPLOSS_APPLIED" property="malfunction/blade_tip_loss_applied" type="f64"/>
  </shared_memory>
  <console/>
</rotorsim>
