<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <TypeDefinitions><SimpleType name="Angle"><Real unit="rad" displayUnit="deg"/></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <!-- <ScalarVariable name="in a comment" valueReference="9"> -->
    <ScalarVariable name="b" valueReference="1" causality="output" description="x &amp; y"><Real declaredType="Angle"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="2" causality="input"><Integer start="3"/><Annotations><Tool name="t"><![CDATA[<ScalarVariable name="cdata">]]></Tool></Annotations></ScalarVariable>
    <ScalarVariable name="d[1]" valueReference="3" causality="output"><Real/></ScalarVariable><ScalarVariable name="d[2]" valueReference="3" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="3"/><Unknown index="4" dependencies=""/>
      <Unknown index="5"/></Outputs>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
