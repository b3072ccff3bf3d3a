<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="Reference" instantiationToken="{9e64b1d3-7f25-4c08-a1e9-52d7c3f80b16}" description="Reference trajectory (flight director): desired position with four derivatives and desired heading with two, analytic in time; the thesis&apos; waypoint table by default" author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="Reference" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="AngularAcceleration" quantity="AngularAcceleration" unit="rad/s2"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Jerk" quantity="Jerk" unit="m/s3"/>
    <Float64Type name="Snap" quantity="Snap" unit="m/s4"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="1/s2" unit="1/s2"/>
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
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <String name="trajectory" valueReference="1000001" description="linear | filtered | smooth | minsnap (through the waypoints) | hover | circle | helix | lissajous" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <String name="waypoints" valueReference="1000002" description="waypoint table: rows &apos;t, x, y, z, psi&apos; (s, m, m, m, rad; z down) separated by newlines or &apos;;&apos;" causality="parameter" variability="fixed">
      <Start value="0,0,0,0,0; 5,1,1,-1,0; 10,1,0,-2,0; 15,0,0,-3,0; 20,-1,-1,-4,0; 25,-1,-1,-5,0; 30,0,0,-6,0"/>
    </String>
    <String name="waypoints_file" valueReference="1000003" description="waypoint table file, read instead of &apos;waypoints&apos; when not empty; relative paths are resolved against the FMU&apos;s resources folder" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="a_max" valueReference="1000004" description="linear: acceleration of each axis in the corners" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="2.0"/>
    <Float64 name="yaw_accel_max" valueReference="1000005" description="linear: yaw acceleration in the corners" causality="parameter" variability="fixed" declaredType="AngularAcceleration" min="0.0" start="2.0"/>
    <Float64 name="position[1]" valueReference="1000006" description="hover position; centre of the circle and of the Lissajous curve (z down)" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="position[2]" valueReference="1000007" description="hover position; centre of the circle and of the Lissajous curve (z down)" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="position[3]" valueReference="1000008" description="hover position; centre of the circle and of the Lissajous curve (z down)" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="radius" valueReference="1000009" description="circle radius" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="1.0"/>
    <Float64 name="angular_rate" valueReference="1000010" description="circle angular rate about +z (z down: clockwise seen from above)" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.5"/>
    <Float64 name="phase" valueReference="1000011" description="circle angle at t = 0" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="amplitude[1]" valueReference="1000012" description="Lissajous amplitude per axis" causality="parameter" variability="fixed" declaredType="Length" start="1.0"/>
    <Float64 name="amplitude[2]" valueReference="1000013" description="Lissajous amplitude per axis" causality="parameter" variability="fixed" declaredType="Length" start="1.0"/>
    <Float64 name="amplitude[3]" valueReference="1000014" description="Lissajous amplitude per axis" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="frequency[1]" valueReference="1000015" description="Lissajous angular frequency per axis" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.5"/>
    <Float64 name="frequency[2]" valueReference="1000016" description="Lissajous angular frequency per axis" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="1.0"/>
    <Float64 name="frequency[3]" valueReference="1000017" description="Lissajous angular frequency per axis" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="lissajous_phase[1]" valueReference="1000018" description="Lissajous phase per axis" causality="parameter" variability="fixed" declaredType="Angle" start="0.0"/>
    <Float64 name="lissajous_phase[2]" valueReference="1000019" description="Lissajous phase per axis" causality="parameter" variability="fixed" declaredType="Angle" start="0.0"/>
    <Float64 name="lissajous_phase[3]" valueReference="1000020" description="Lissajous phase per axis" causality="parameter" variability="fixed" declaredType="Angle" start="0.0"/>
    <Float64 name="yaw" valueReference="1000021" description="yaw at t = 0 (hover, circle, lissajous)" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="yaw_rate" valueReference="1000022" description="heading rate (circle, lissajous)" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="xd[1]" valueReference="1000023" description="desired position, inertial, z down" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="xd[2]" valueReference="1000024" description="desired position, inertial, z down" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="xd[3]" valueReference="1000025" description="desired position, inertial, z down" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="vd[1]" valueReference="1000026" description="desired velocity" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="vd[2]" valueReference="1000027" description="desired velocity" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="vd[3]" valueReference="1000028" description="desired velocity" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="ad[1]" valueReference="1000029" description="desired acceleration" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="ad[2]" valueReference="1000030" description="desired acceleration" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="ad[3]" valueReference="1000031" description="desired acceleration" causality="output" variability="continuous" declaredType="Acceleration"/>
    <Float64 name="jd[1]" valueReference="1000032" description="desired jerk" causality="output" variability="continuous" declaredType="Jerk"/>
    <Float64 name="jd[2]" valueReference="1000033" description="desired jerk" causality="output" variability="continuous" declaredType="Jerk"/>
    <Float64 name="jd[3]" valueReference="1000034" description="desired jerk" causality="output" variability="continuous" declaredType="Jerk"/>
    <Float64 name="sd[1]" valueReference="1000035" description="desired snap" causality="output" variability="continuous" declaredType="Snap"/>
    <Float64 name="sd[2]" valueReference="1000036" description="desired snap" causality="output" variability="continuous" declaredType="Snap"/>
    <Float64 name="sd[3]" valueReference="1000037" description="desired snap" causality="output" variability="continuous" declaredType="Snap"/>
    <Float64 name="b1d[1]" valueReference="1000038" description="desired heading direction (cos yaw, sin yaw, 0)" causality="output" variability="continuous"/>
    <Float64 name="b1d[2]" valueReference="1000039" description="desired heading direction (cos yaw, sin yaw, 0)" causality="output" variability="continuous"/>
    <Float64 name="b1d[3]" valueReference="1000040" description="desired heading direction (cos yaw, sin yaw, 0)" causality="output" variability="continuous"/>
    <Float64 name="db1d[1]" valueReference="1000041" description="derivative of b1d" causality="output" variability="continuous" declaredType="1/s"/>
    <Float64 name="db1d[2]" valueReference="1000042" description="derivative of b1d" causality="output" variability="continuous" declaredType="1/s"/>
    <Float64 name="db1d[3]" valueReference="1000043" description="derivative of b1d" causality="output" variability="continuous" declaredType="1/s"/>
    <Float64 name="d2b1d[1]" valueReference="1000044" description="second derivative of b1d" causality="output" variability="continuous" declaredType="1/s2"/>
    <Float64 name="d2b1d[2]" valueReference="1000045" description="second derivative of b1d" causality="output" variability="continuous" declaredType="1/s2"/>
    <Float64 name="d2b1d[3]" valueReference="1000046" description="second derivative of b1d" causality="output" variability="continuous" declaredType="1/s2"/>
    <Float64 name="yawd" valueReference="1000047" description="desired yaw" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Boolean name="allocate_times" valueReference="1000048" description="minsnap: replace the table&apos;s times after the first by durations proportional to the distances between waypoints, scaled so that the largest speed is v_max" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="v_max" valueReference="1000049" description="minsnap with allocate_times: largest speed along the path" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="2.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1000023" dependencies=""/>
    <Output valueReference="1000024" dependencies=""/>
    <Output valueReference="1000025" dependencies=""/>
    <Output valueReference="1000026" dependencies=""/>
    <Output valueReference="1000027" dependencies=""/>
    <Output valueReference="1000028" dependencies=""/>
    <Output valueReference="1000029" dependencies=""/>
    <Output valueReference="1000030" dependencies=""/>
    <Output valueReference="1000031" dependencies=""/>
    <Output valueReference="1000032" dependencies=""/>
    <Output valueReference="1000033" dependencies=""/>
    <Output valueReference="1000034" dependencies=""/>
    <Output valueReference="1000035" dependencies=""/>
    <Output valueReference="1000036" dependencies=""/>
    <Output valueReference="1000037" dependencies=""/>
    <Output valueReference="1000038" dependencies=""/>
    <Output valueReference="1000039" dependencies=""/>
    <Output valueReference="1000040" dependencies=""/>
    <Output valueReference="1000041" dependencies=""/>
    <Output valueReference="1000042" dependencies=""/>
    <Output valueReference="1000043" dependencies=""/>
    <Output valueReference="1000044" dependencies=""/>
    <Output valueReference="1000045" dependencies=""/>
    <Output valueReference="1000046" dependencies=""/>
    <Output valueReference="1000047" dependencies=""/>
    <InitialUnknown valueReference="1000023"/>
    <InitialUnknown valueReference="1000024"/>
    <InitialUnknown valueReference="1000025"/>
    <InitialUnknown valueReference="1000026"/>
    <InitialUnknown valueReference="1000027"/>
    <InitialUnknown valueReference="1000028"/>
    <InitialUnknown valueReference="1000029"/>
    <InitialUnknown valueReference="1000030"/>
    <InitialUnknown valueReference="1000031"/>
    <InitialUnknown valueReference="1000032"/>
    <InitialUnknown valueReference="1000033"/>
    <InitialUnknown valueReference="1000034"/>
    <InitialUnknown valueReference="1000035"/>
    <InitialUnknown valueReference="1000036"/>
    <InitialUnknown valueReference="1000037"/>
    <InitialUnknown valueReference="1000038"/>
    <InitialUnknown valueReference="1000039"/>
    <InitialUnknown valueReference="1000040"/>
    <InitialUnknown valueReference="1000041"/>
    <InitialUnknown valueReference="1000042"/>
    <InitialUnknown valueReference="1000043"/>
    <InitialUnknown valueReference="1000044"/>
    <InitialUnknown valueReference="1000045"/>
    <InitialUnknown valueReference="1000046"/>
    <InitialUnknown valueReference="1000047"/>
  </ModelStructure>
</fmiModelDescription>
