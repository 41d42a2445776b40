<!-- expect: line=6 element=colour text="unknown element inside <part>" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="100"/>
    <colour value="red"/>
  </part>
</rotorsim>
