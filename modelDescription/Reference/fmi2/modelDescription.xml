<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Reference" guid="{9e64b1d3-7f25-4c08-a1e9-52d7c3f80b16}" description="Reference trajectory (flight director): desired position with four derivatives and desired heading with two, analytic in time; the thesis&apos; waypoint table by default" author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Reference" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0" offset="0.0"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="ft" factor="3.280839895013123" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721" offset="0.0"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kn" factor="1.9438444924406046" offset="0.0"/>
    </Unit>
    <Unit name="m/s3">
      <BaseUnit m="1" s="-3"/>
    </Unit>
    <Unit name="m/s4">
      <BaseUnit m="1" s="-4"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="AngularAcceleration">
      <Real quantity="AngularAcceleration" unit="rad/s2"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="Angle.deg">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="Jerk">
      <Real quantity="Jerk" unit="m/s3"/>
    </SimpleType>
    <SimpleType name="Snap">
      <Real quantity="Snap" unit="m/s4"/>
    </SimpleType>
    <SimpleType name="1/s">
      <Real unit="1/s"/>
    </SimpleType>
    <SimpleType name="1/s2">
      <Real unit="1/s2"/>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes and steps"/>
    <Category name="logStatusWarning" description="Calls that returned Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned Discard"/>
    <Category name="logStatusError" description="Calls that returned Error"/>
    <Category name="logStatusFatal" description="Calls that returned Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.02"/>
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="trajectory" valueReference="1" description="linear | filtered | smooth | minsnap (through the waypoints) | hover | circle | helix | lissajous" causality="parameter" variability="fixed">
      <String start="linear"/>
    </ScalarVariable>
    <ScalarVariable name="waypoints" valueReference="2" description="waypoint table: rows &apos;t, x, y, z, psi&apos; (s, m, m, m, rad; z down) separated by newlines or &apos;;&apos;" causality="parameter" variability="fixed">
      <String start="0,0,0,0,0; 5,1,1,-1,0; 10,1,0,-2,0; 15,0,0,-3,0; 20,-1,-1,-4,0; 25,-1,-1,-5,0; 30,0,0,-6,0"/>
    </ScalarVariable>
    <ScalarVariable name="waypoints_file" valueReference="3" description="waypoint table file, read instead of &apos;waypoints&apos; when not empty; relative paths are resolved against the FMU&apos;s resources folder" causality="parameter" variability="fixed">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="a_max" valueReference="4" description="linear: acceleration of each axis in the corners" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_accel_max" valueReference="5" description="linear: yaw acceleration in the corners" causality="parameter" variability="fixed">
      <Real declaredType="AngularAcceleration" unit="rad/s2" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[1]" valueReference="6" description="hover position; centre of the circle and of the Lissajous curve (z down)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[2]" valueReference="7" description="hover position; centre of the circle and of the Lissajous curve (z down)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="position[3]" valueReference="8" description="hover position; centre of the circle and of the Lissajous curve (z down)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="radius" valueReference="9" description="circle radius" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="angular_rate" valueReference="10" description="circle angular rate about +z (z down: clockwise seen from above)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="phase" valueReference="11" description="circle angle at t = 0" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude[1]" valueReference="12" description="Lissajous amplitude per axis" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude[2]" valueReference="13" description="Lissajous amplitude per axis" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="amplitude[3]" valueReference="14" description="Lissajous amplitude per axis" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="frequency[1]" valueReference="15" description="Lissajous angular frequency per axis" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="frequency[2]" valueReference="16" description="Lissajous angular frequency per axis" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="frequency[3]" valueReference="17" description="Lissajous angular frequency per axis" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lissajous_phase[1]" valueReference="18" description="Lissajous phase per axis" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lissajous_phase[2]" valueReference="19" description="Lissajous phase per axis" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="lissajous_phase[3]" valueReference="20" description="Lissajous phase per axis" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw" valueReference="21" description="yaw at t = 0 (hover, circle, lissajous)" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_rate" valueReference="22" description="heading rate (circle, lissajous)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xd[1]" valueReference="23" description="desired position, inertial, z down" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xd[2]" valueReference="24" description="desired position, inertial, z down" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="xd[3]" valueReference="25" description="desired position, inertial, z down" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="vd[1]" valueReference="26" description="desired velocity" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vd[2]" valueReference="27" description="desired velocity" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="vd[3]" valueReference="28" description="desired velocity" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ad[1]" valueReference="29" description="desired acceleration" causality="output" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ad[2]" valueReference="30" description="desired acceleration" causality="output" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="ad[3]" valueReference="31" description="desired acceleration" causality="output" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="jd[1]" valueReference="32" description="desired jerk" causality="output" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="jd[2]" valueReference="33" description="desired jerk" causality="output" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="jd[3]" valueReference="34" description="desired jerk" causality="output" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3"/>
    </ScalarVariable>
    <ScalarVariable name="sd[1]" valueReference="35" description="desired snap" causality="output" variability="continuous">
      <Real declaredType="Snap" unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="sd[2]" valueReference="36" description="desired snap" causality="output" variability="continuous">
      <Real declaredType="Snap" unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="sd[3]" valueReference="37" description="desired snap" causality="output" variability="continuous">
      <Real declaredType="Snap" unit="m/s4"/>
    </ScalarVariable>
    <ScalarVariable name="b1d[1]" valueReference="38" description="desired heading direction (cos yaw, sin yaw, 0)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="b1d[2]" valueReference="39" description="desired heading direction (cos yaw, sin yaw, 0)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="b1d[3]" valueReference="40" description="desired heading direction (cos yaw, sin yaw, 0)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="db1d[1]" valueReference="41" description="derivative of b1d" causality="output" variability="continuous">
      <Real declaredType="1/s" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[2]" valueReference="42" description="derivative of b1d" causality="output" variability="continuous">
      <Real declaredType="1/s" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[3]" valueReference="43" description="derivative of b1d" causality="output" variability="continuous">
      <Real declaredType="1/s" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[1]" valueReference="44" description="second derivative of b1d" causality="output" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[2]" valueReference="45" description="second derivative of b1d" causality="output" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[3]" valueReference="46" description="second derivative of b1d" causality="output" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2"/>
    </ScalarVariable>
    <ScalarVariable name="yawd" valueReference="47" description="desired yaw" causality="output" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="allocate_times" valueReference="48" description="minsnap: replace the table&apos;s times after the first by durations proportional to the distances between waypoints, scaled so that the largest speed is v_max" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="v_max" valueReference="49" description="minsnap with allocate_times: largest speed along the path" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" min="0.0" start="2.0"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
