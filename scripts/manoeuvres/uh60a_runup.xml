<?xml version="1.0"?>
<!-- Engine start and rotor run-up on the ground (models/uh60a.xml starts on its contact points with the
     engines stopped), as the lift-off scenario's first phases (src/scenario/Liftoff.cpp,
     docs/scenarios.md): collective down and the holds off, the engines to ground idle, after 10 s to
     flight (governed); the governor runs the rotor up to its 27 rad/s. Then engine 1 fails (a
     malfunction is a property write) and the other carries the flat-pitch rotor alone.
       build/rotorsim fly models/uh60a.xml scripts/manoeuvres/uh60a_runup.xml --out out/uh60a_runup
     Bounds (ours): rotor speed within 2 % of its reference once governed, at most 5 % below it in
     the 10 s after the engine failure and within 1 % again after that (the lift-off scenario's
     speed_tolerance band); the aircraft stays on the ground and its heading within 15 deg (on its
     wheels or skids with the pedals centred it creeps round under the rotor torque). -->
<script name="uh60a_runup" model="uh60a">
  <initial>
    <set property="fcs/collective" value="0"/>
    <set property="fcs/attitude_hold" value="0"/>
    <set property="fcs/heading_hold" value="0"/>
    <set property="rotor/main/drive/engine_mode" value="0"/>
  </initial>
  <run duration="70"/>
  <event name="engines to flight (governed)" time="10">
    <set property="rotor/main/drive/engine_mode" value="2"/>
  </event>
  <event name="rotor speed within 1 % of its reference" when="rotor/main/omega_rad_s &gt;= 26.73"/>
  <event name="engine 1 fails" time="50">
    <set property="engine[1]/failed" value="1"/>
  </event>
  <output properties="rotor/main/omega_rad_s,rotor/main/drive_torque_N_m,rotor/main/drive/engine_mode,engine[*]/ng,engine[*]/turbine_torque_N_m,engine[*]/failed,fuselage/height_m,fuselage/phi_deg,fuselage/theta_deg,fuselage/psi_deg" rate_hz="60"/>
  <criterion name="rotor governed, two engines" property="rotor/main/omega_rad_s" min="26.46" max="27.54" from="40" to="50"/>
  <criterion name="engine failure: rotor speed dip" property="rotor/main/omega_rad_s" min="25.65" max="27.54" from="50" to="60"/>
  <criterion name="governed again on one engine" property="rotor/main/omega_rad_s" min="26.73" max="27.27" from="60" to="70"/>
  <criterion name="stays on the ground" property="fuselage/height_m" min="-0.3" max="0.3" relative="true"/>
  <criterion name="keeps its heading" property="fuselage/psi_deg" min="-15" max="15" relative="true"/>
</script>
