<!-- expect: line=3 element=part text="unknown attribute 'flavour'" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground" flavour="mint">
    <joint type="free"/>
    <mass value="100"/>
  </part>
</rotorsim>
