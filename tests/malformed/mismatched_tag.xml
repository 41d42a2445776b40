<!-- expect: line=3 element=part text="XML syntax error" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="100"/>
  </prat>
</rotorsim>
