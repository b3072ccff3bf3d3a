<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t">
  <CoSimulation modelIdentifier="m" fixedInternalStepSize="1e-3"/>
  <TypeDefinitions><Float64Type name="P" unit="m"/></TypeDefinitions>
  <ModelVariables>
    <UInt64 name="n" valueReference="5" causality="structuralParameter" variability="fixed" start="2"/>
    <Float64 name="A" valueReference="1" causality="output" declaredType="P" start="1 2 3 4 5 6"><Dimension start="3"/><Dimension valueReference="5"/></Float64>
    <String name="s" valueReference="2" causality="parameter" variability="fixed"><Start value="a &amp; b"/></String>
  </ModelVariables>
  <ModelStructure><Output valueReference="1" dependencies="5"/></ModelStructure>
</fmiModelDescription>
