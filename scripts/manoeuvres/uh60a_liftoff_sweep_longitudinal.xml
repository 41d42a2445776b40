<?xml version="1.0"?>
<!-- UH-60A (models/uh60a.xml) in the hover the lift-off scenario reaches and holds (20 m, hub 21.6 m:
     h/R 2.6, docs/scenarios.md; <initial><liftoff/>, no trim needed), the holds then off: the same
     sweep as uh60a_hover_sweep_longitudinal.xml, which starts from a trim instead. A longitudinal-cyclic frequency
     sweep with the math pilot holding pitch within 5 deg and roll within 10 deg, heading and height
     loosely, as in the CAE framework paper's fig. 15 [Theophanides & Spira, "An object-oriented
     framework for blade element rotor modelling and scalable flight mechanics simulation"] and a
     piloted sweep [Tischler & Remple, "Aircraft and Rotorcraft System Identification", 2nd ed. 2012,
     ch. 5]: 0.1 to 2 Hz in 90 s, logarithmic, 10 % of stick travel, faded in and out over 5 s; SAS on,
     holds off. The times are from the start of the sweep run (the CSV's simulation/time_s starts
     where the lift-off scenario ended, about 93 s).
       build/rotorsim fly models/uh60a.xml scripts/manoeuvres/uh60a_liftoff_sweep_longitudinal.xml --out out/uh60a_liftoff_sweep
       build/rotorsim freqresp out/uh60a_liftoff_sweep/run.csv --input fcs/longitudinal --output fuselage/q_deg_s \
           --window-s 20 --f-max 2 --out out/uh60a_liftoff_sweep -->
<script name="uh60a_liftoff_sweep_longitudinal" model="uh60a">
  <initial>
    <liftoff/>
    <set property="fcs/sas" value="1"/>
    <set property="fcs/attitude_hold" value="0"/>
    <set property="fcs/heading_hold" value="0"/>
  </initial>
  <run duration="105"/>
  <event name="longitudinal sweep" time="5">
    <sweep property="fcs/longitudinal" amplitude="0.1" f_start_hz="0.1" f_end_hz="2" duration="90" fade_s="5"/>
    <pilot interval="0.02" duration="100">
      <hold attitude="fuselage/theta_deg" control="fcs/longitudinal" bound="5" kp="0.04" kd="0.02" ki="0.01" authority="0.3"/>
      <hold attitude="fuselage/phi_deg" control="fcs/lateral" bound="10" kp="0.02" kd="0.01" ki="0.005" authority="0.3"/>
      <hold attitude="fuselage/psi_deg" control="fcs/pedal" bound="10" kp="-0.02" kd="-0.02" ki="-0.005" authority="0.3" wrap="true"/>
      <hold attitude="fuselage/height_m" control="fcs/collective" bound="10" kp="0.01" kd="0.02" ki="0.002" authority="0.2"/>
    </pilot>
  </event>
  <output properties="fcs/*,fuselage/*,rotor/main/theta*_rad,rotor/main/omega_rad_s" rate_hz="60"/>
  <criterion name="pitch held within 5 deg" property="fuselage/theta_deg" min="-5" max="5" relative="true" from="5" to="100"/>
  <criterion name="roll held within 10 deg" property="fuselage/phi_deg" min="-10" max="10" relative="true" from="5" to="100"/>
  <criterion name="rotor speed within 3 %" property="rotor/main/omega_rad_s" min="26.19" max="27.81"/>
</script>
