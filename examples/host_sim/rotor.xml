<?xml version="1.0"?>
<!-- UH-60A Black Hawk: free fuselage with a 4-blade fully articulated main rotor
     (coincident flap/lag hinges, feathering bearing, nonlinear lag damper).
     Structure only: blade-element aerodynamics and inflow come in a later issue,
     so in flight this model falls under gravity with its rotor governed.
     Numbers: ../shared/reference/uh60a/DATASHEET.md (NASA CR-166309, GenHel,
     transcribed in marek-cel/mscsim-docs, CC0). Body axes x fwd, y right, z down;
     origin at the 7258 kg CG (SL 9.09 m, WL 6.38 m). -->
<rotorsim name="uh60a_articulated" version="1">
  <simulation integrator="rk4">
    <dt value="0.001" unit="s"/>
    <duration value="5" unit="s"/>
    <output_interval value="0.01" unit="s"/>
  </simulation>

  <part name="fuselage" kind="body" parent="ground">
    <joint type="free"/>
    <!-- gross mass and inertia at 7258 kg, CR-166309 (DATASHEET 13a). Ixz: the
         source's product of inertia +2134 (+sum m x z) is the tensor element -2134. -->
    <mass value="7258" unit="kg"/>
    <inertia value="7406 53513 50012 0 -2134 0" unit="kg*m^2"/>
    <initial>
      <position value="0 0 -200" unit="m"/>
    </initial>
  </part>

  <rotor name="main" parent="fuselage" blades="4" direction="ccw">
    <!-- hub SL 8.67 / WL 8.00 about the CG (DATASHEET 14) -->
    <location value="0.42 0 -1.62" unit="m"/>
    <!-- 3 deg, direction not stated in the transcription: read as forward (DATASHEET 3, 16.8) -->
    <shaft_tilt value="3" unit="deg"/>
    <radius value="8.18" unit="m"/>
    <speed value="27" unit="rad/s"/>
    <!-- proportional governor stand-in until the engine issue -->
    <drive mode="governor">
      <torque value="0" unit="N*m"/>
      <gain value="2e5" unit="N*m*s/rad"/>
      <max_torque value="1e5" unit="N*m"/>
    </drive>
    <controls>
      <theta0 value="15" unit="deg"/>
      <theta1s value="-2" unit="deg"/>
      <theta1c value="1" unit="deg"/>
    </controls>
    <!-- hub mass and inertia are not in the reference data: engineering estimate -->
    <hub>
      <mass value="300" unit="kg"/>
      <polar_inertia value="60" unit="kg*m^2"/>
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
      <!-- lag damper force vs stroke rate, CR-166309 (uh60_main_rotor_fldmr.csv,
           odd-extended to negative rates). The lever arm is not in the reference
           data: 0.2 m is an estimate. -->
      <damper file="uh60_main_rotor_fldmr.csv" x_unit="m/s" y_unit="N">
        <arm value="0.2" unit="m"/>
      </damper>
    </hinge>
    <hinge type="feather">
      <offset value="0.38" unit="m"/>
    </hinge>
    <!-- one rigid blade; m, S, I about the flap hinge from CR-166309 (DATASHEET 3b).
         Lag inertia taken equal to flap inertia; torsion inertia is an estimate
         (~ m c^2 / 12 x 0.5 for c = 0.53 m). -->
    <blade segments="1">
      <mass value="116.53" unit="kg"/>
      <first_moment value="385.66" unit="kg*m"/>
      <inertia value="2050.81" unit="kg*m^2"/>
      <torsion_inertia value="2.7" unit="kg*m^2"/>
    </blade>
  </rotor>
</rotorsim>
