<!-- expect: line=3 element=dt text="power '400' in unit 's*km^400/km^400' is out of range" -->
<rotorsim name="bad" version="1">
  <simulation><dt value="0.001" unit="s*km^400/km^400"/></simulation>
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
</rotorsim>
