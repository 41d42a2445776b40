<!-- expect: line=5 element=mass text="'abc' is not a finite number" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="abc"/>
  </part>
</rotorsim>
