<?xml version="1.0"?>
<!-- Soak (scripts/soak.sh, docs/reliability.md "Soak"): the UH-60A trimmed in level flight at 80 kt
     (<initial><trim>), SAS, attitude and heading holds on, flown for DURATION s in still air (a trim
     needs still air: a model with <turbulence> is refused, docs/trim.md), the math pilot holding
     the height with the collective. scripts/soak.sh replaces DURATION. -->
<script name="uh60a_80kt_soak" model="uh60a">
  <initial>
    <set property="fcs/sas" value="1"/>
    <set property="fcs/attitude_hold" value="1"/>
    <set property="fcs/heading_hold" value="1"/>
    <trim speed_kt="80" altitude_m="300"/>
  </initial>
  <run duration="DURATION"/>
  <event name="height hold" time="0">
    <pilot interval="0.02">
      <hold attitude="fuselage/height_m" control="fcs/collective" bound="5" kp="0.01" kd="0.02" ki="0.002" authority="0.2"/>
    </pilot>
  </event>
  <output properties="simulation/*,fuselage/*,fcs/collective,fcs/longitudinal,fcs/lateral,fcs/pedal,rotor/main/omega_rad_s,rotor/main/aero_power_W,engine[*]/shaft_power_W,engine[*]/wf,atmosphere/gust_*" rate_hz="50"/>
  <criterion name="height within 30 m" property="fuselage/height_m" min="-30" max="30" relative="true"/>
  <criterion name="rotor speed within 3 %" property="rotor/main/omega_rad_s" min="26.19" max="27.81"/>
</script>
