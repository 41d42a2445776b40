<!-- expect: line=5 element=mass text="XML syntax error: an element is not closed" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="100"
  </part>
</rotorsim>
