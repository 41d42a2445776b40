<?xml version="1.0"?>
<!-- Soak (scripts/soak.sh, docs/reliability.md "Soak"): the UH-60A in the hover the lift-off scenario
     reaches (<initial><liftoff/>: 20 m wheel height, attitude and heading holds on as the scenario
     leaves them), then flown for DURATION s in the Dryden turbulence soak.sh adds to the model, the
     math pilot holding the height with the collective (the gains of
     uh60a_liftoff_sweep_longitudinal.xml). scripts/soak.sh replaces DURATION. -->
<script name="uh60a_hover_soak" model="uh60a">
  <initial>
    <liftoff/>
    <set property="fcs/sas" value="1"/>
    <set property="fcs/attitude_hold" value="1"/>
    <set property="fcs/heading_hold" value="1"/>
  </initial>
  <run duration="DURATION"/>
  <event name="height hold" time="0">
    <pilot interval="0.02">
      <hold attitude="fuselage/height_m" control="fcs/collective" bound="5" kp="0.01" kd="0.02" ki="0.002" authority="0.2"/>
    </pilot>
  </event>
  <output properties="simulation/*,fuselage/*,fcs/collective,fcs/longitudinal,fcs/lateral,fcs/pedal,rotor/main/omega_rad_s,rotor/main/aero_power_W,engine[*]/shaft_power_W,engine[*]/wf,atmosphere/gust_*" rate_hz="50"/>
  <criterion name="height within 15 m" property="fuselage/height_m" min="-15" max="15" relative="true"/>
  <criterion name="rotor speed within 3 %" property="rotor/main/omega_rad_s" min="26.19" max="27.81"/>
</script>
