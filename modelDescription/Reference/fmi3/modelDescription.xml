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
    <String name="trajectory" valueReference="1" description="linear | filtered | smooth | minsnap (through the waypoints) | hover | circle | helix | lissajous" causality="parameter" variability="fixed">
      <Start value="linear"/>
    </String>
    <String name="waypoints" valueReference="2" description="waypoint table: rows &apos;t, x, y, z, psi&apos; (s, m, m, m, rad; z down) separated by newlines or &apos;;&apos;" causality="parameter" variability="fixed">
      <Start value="0,0,0,0,0; 5,1,1,-1,0; 10,1,0,-2,0; 15,0,0,-3,0; 20,-1,-1,-4,0; 25,-1,-1,-5,0; 30,0,0,-6,0"/>
    </String>
    <String name="waypoints_file" valueReference="3" description="waypoint table file, read instead of &apos;waypoints&apos; when not empty; relative paths are resolved against the FMU&apos;s resources folder" causality="parameter" variability="fixed">
      <Start value=""/>
    </String>
    <Float64 name="a_max" valueReference="4" description="linear: acceleration of each axis in the corners" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="2.0"/>
    <Float64 name="yaw_accel_max" valueReference="5" description="linear: yaw acceleration in the corners" causality="parameter" variability="fixed" declaredType="AngularAcceleration" min="0.0" start="2.0"/>
    <Float64 name="position" valueReference="6" description="hover position; centre of the circle and of the Lissajous curve (z down)" causality="parameter" variability="fixed" declaredType="Length" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="radius" valueReference="7" description="circle radius" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="1.0"/>
    <Float64 name="angular_rate" valueReference="8" description="circle angular rate about +z (z down: clockwise seen from above)" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.5"/>
    <Float64 name="phase" valueReference="9" description="circle angle at t = 0" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="amplitude" valueReference="10" description="Lissajous amplitude per axis" causality="parameter" variability="fixed" declaredType="Length" start="1.0 1.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="frequency" valueReference="11" description="Lissajous angular frequency per axis" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.5 1.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="lissajous_phase" valueReference="12" description="Lissajous phase per axis" causality="parameter" variability="fixed" declaredType="Angle" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="yaw" valueReference="13" description="yaw at t = 0 (hover, circle, lissajous)" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="yaw_rate" valueReference="14" description="heading rate (circle, lissajous)" causality="parameter" variability="fixed" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="xd" valueReference="15" description="desired position, inertial, z down" causality="output" variability="continuous" declaredType="Length">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="vd" valueReference="16" description="desired velocity" causality="output" variability="continuous" declaredType="Velocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ad" valueReference="17" description="desired acceleration" causality="output" variability="continuous" declaredType="Acceleration">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="jd" valueReference="18" description="desired jerk" causality="output" variability="continuous" declaredType="Jerk">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sd" valueReference="19" description="desired snap" causality="output" variability="continuous" declaredType="Snap">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="b1d" valueReference="20" description="desired heading direction (cos yaw, sin yaw, 0)" causality="output" variability="continuous">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="db1d" valueReference="21" description="derivative of b1d" causality="output" variability="continuous" declaredType="1/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="d2b1d" valueReference="22" description="second derivative of b1d" causality="output" variability="continuous" declaredType="1/s2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="yawd" valueReference="23" description="desired yaw" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Boolean name="allocate_times" valueReference="24" description="minsnap: replace the table&apos;s times after the first by durations proportional to the distances between waypoints, scaled so that the largest speed is v_max" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="v_max" valueReference="25" description="minsnap with allocate_times: largest speed along the path" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="2.0"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
  </ModelStructure>
</fmiModelDescription>
