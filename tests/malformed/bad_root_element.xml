<!-- expect: line=2 element=helicopter text="root element must be <rotorsim>" -->
<helicopter name="bad">
</helicopter>
