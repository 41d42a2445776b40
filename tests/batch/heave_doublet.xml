<?xml version="1.0"?>
<!-- A collective doublet on the heave rig (models/heave_rotor.xml): 1 s of flight, a +-0.02 rad
     doublet of 0.1 s each way at 0.1 s. A cheap fly case for the batch tests (tests/test_batch.cpp);
     the thrust bound is wide (the rig hovers at about 21.6 kN): it fails only when the run does. -->
<script name="heave_doublet" model="heave_rotor">
  <run duration="1"/>
  <event name="collective doublet" time="0.1">
    <doublet property="rotor/main/theta0_rad" amplitude="0.02" width="0.1"/>
  </event>
  <output properties="rotor/main/thrust_N,rotor/main/theta0_rad,atmosphere/gust_down_m_s" rate_hz="100"/>
  <criterion name="thrust positive" property="rotor/main/thrust_N" min="0"/>
</script>
