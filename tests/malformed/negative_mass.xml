<!-- expect: line=5 element=mass text="negative mass" -->
<rotorsim name="bad" version="1">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="-5" unit="kg"/>
  </part>
</rotorsim>
