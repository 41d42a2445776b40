<?xml version="1.0"?>
<!-- A collective doublet on the heave rig (models/heave_rotor.xml) in Dryden turbulence: the batch's
     Monte-Carlo example (examples/batch/heave_turbulence.json gives each case its own turbulence seed
     and a scattered collective; docs/batch.md). 4 s from rest at the hover collective of the closed
     form (14.2 deg = 0.2478 rad, the model's comment), a +-0.02 rad doublet of 0.5 s each way at 1 s.
     The criterion bounds the thrust's swing; the figures of interest are the measured extremes. -->
<script name="heave_gust_doublet" model="heave_rotor">
  <run duration="4"/>
  <event name="collective doublet" time="1">
    <doublet property="rotor/main/theta0_rad" amplitude="0.02" width="0.5"/>
  </event>
  <output properties="rotor/main/thrust_N,rotor/main/theta0_rad,rotor/main/lambda0,atmosphere/gust_down_m_s" rate_hz="50"/>
  <criterion name="thrust within 10 kN .. 35 kN" property="rotor/main/thrust_N" min="10000" max="35000" from="0.5"/>
  <criterion name="gust down within 10 m/s" property="atmosphere/gust_down_m_s" min="-10" max="10"/>
</script>
