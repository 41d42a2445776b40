<!-- expect: line=2 element=rotorsim text="attribute 'version' = '4294967297' is out of range" -->
<rotorsim name="bad" version="4294967297">
  <part name="fuselage" parent="ground">
    <joint type="free"/>
    <mass value="1000"/><inertia value="100 100 100"/>
  </part>
</rotorsim>
