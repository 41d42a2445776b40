<!-- expect: line=5 element=mass text="unknown unit 'furlong'" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="100" unit="furlong"/>
  </part>
</rotorsim>
