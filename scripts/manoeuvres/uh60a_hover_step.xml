<?xml version="1.0"?>
<!-- UH-60A (models/uh60a.xml) in a trimmed hover out of ground effect: a 2 % aft longitudinal-stick step at
     1 s, SAS on and the attitude and heading holds off, 4 s of free response (a hovering helicopter's
     pitch response to a step diverges slowly: the bounds stop the card, they do not judge it).
     Starts from the trim (<initial><trim>; rotorsim fly exits 4 when there is none).
       build/rotorsim fly models/uh60a.xml scripts/manoeuvres/uh60a_hover_step.xml --out out/uh60a_hover_step -->
<script name="uh60a_hover_step" model="uh60a">
  <initial>
    <set property="fcs/sas" value="1"/>
    <set property="fcs/attitude_hold" value="0"/>
    <set property="fcs/heading_hold" value="0"/>
    <trim speed_kt="0" altitude_m="100"/>
  </initial>
  <run duration="5"/>
  <event name="longitudinal step" time="1">
    <step property="fcs/longitudinal" delta="0.02"/>
  </event>
  <output properties="fcs/*,fuselage/*,rotor/main/theta*_rad,rotor/main/omega_rad_s" rate_hz="60"/>
  <criterion name="pitch within 30 deg" property="fuselage/theta_deg" min="-30" max="30" relative="true"/>
  <criterion name="roll within 30 deg" property="fuselage/phi_deg" min="-30" max="30" relative="true"/>
  <criterion name="rotor speed within 3 %" property="rotor/main/omega_rad_s" min="26.19" max="27.81"/>
</script>
