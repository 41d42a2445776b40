<!-- expect: line=7 element=table text="needs x_unit=" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
    <aero_body name="tp"><location value="-5 0 0" unit="m"/><reference_area value="2" unit="m^2"/>
      <table coefficient="lift" variable="alpha" file="../../models/uh60_aero_stab_h.csv" y_column="3"/>
    </aero_body>
  </part>
</rotorsim>
