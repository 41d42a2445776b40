<?xml version="1.0"?>
<!-- UH-60A (models/uh60a.xml) in trimmed level flight at 60 kt: a longitudinal-stick doublet
     (+-5 %, 1 s each way) at 1 s, then a lateral-stick doublet at 7 s, SAS on and the attitude and
     heading holds off [Tischler & Remple, "Aircraft and Rotorcraft System Identification", 2nd ed.
     2012, ch. 5: doublets for time-domain verification]. Starts from the trim (<initial><trim>; rotorsim fly exits 4 when there is none).
       build/rotorsim fly models/uh60a.xml scripts/manoeuvres/uh60a_60kt_doublet.xml --out out/uh60a_60kt_doublet -->
<script name="uh60a_60kt_doublet" model="uh60a">
  <initial>
    <set property="fcs/sas" value="1"/>
    <set property="fcs/attitude_hold" value="0"/>
    <set property="fcs/heading_hold" value="0"/>
    <trim speed_kt="60" altitude_m="100"/>
  </initial>
  <run duration="12"/>
  <event name="longitudinal doublet" time="1">
    <doublet property="fcs/longitudinal" amplitude="0.05" width="1"/>
  </event>
  <event name="lateral doublet" time="7">
    <doublet property="fcs/lateral" amplitude="0.05" width="1"/>
  </event>
  <output properties="fcs/*,fuselage/*,rotor/main/theta*_rad,rotor/main/omega_rad_s" rate_hz="60"/>
  <criterion name="pitch within 20 deg" property="fuselage/theta_deg" min="-20" max="20" relative="true"/>
  <criterion name="roll within 20 deg" property="fuselage/phi_deg" min="-20" max="20" relative="true"/>
</script>
