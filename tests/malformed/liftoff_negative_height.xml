<!-- expect: line=7 element=liftoff text="<hover_height> must be positive" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
  <liftoff>
    <hover_height value="-5" unit="m"/>
  </liftoff>
</rotorsim>
