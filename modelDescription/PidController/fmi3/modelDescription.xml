<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="PidController" instantiationToken="{c31f7a9e-2b48-4d6a-8e05-9f1b6d3a7c24}" description="QuadSim cascaded PID (position PD, roll/pitch/yaw and altitude PID) with the thesis&apos; gains, sampled with zero-order hold; outputs rotor speed commands" author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="PidController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0" offset="0.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="ft" factor="3.280839895013123" offset="0.0"/>
    </Unit>
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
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
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="N.s2/rad2" unit="N.s2/rad2"/>
    <Float64Type name="N.m.s2/rad2" unit="N.m.s2/rad2"/>
    <Float64Type name="AngularVelocity.rpm" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="Jerk" quantity="Jerk" unit="m/s3"/>
    <Float64Type name="Snap" quantity="Snap" unit="m/s4"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="1/s2" unit="1/s2"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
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
    <Float64 name="m" valueReference="1" description="vehicle mass the controller assumes" causality="parameter" variability="fixed" declaredType="Mass" min="0.0" start="1.5"/>
    <Float64 name="J" valueReference="2" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.082 0.0 0.0 0.0 0.082 0.0 0.0 0.0 0.149">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="g" valueReference="3" description="gravitational acceleration" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="9.81"/>
    <Float64 name="d" valueReference="4" description="arm length, centre to rotor" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.1857"/>
    <Float64 name="cT" valueReference="5" description="rotor thrust coefficient, T = cT w^2" causality="parameter" variability="fixed" declaredType="N.s2/rad2" min="0.0" start="1.355525455359016e-5"/>
    <Float64 name="cQ" valueReference="6" description="rotor reaction-torque coefficient, Q = cQ w^2" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.0" start="2.667280159384542e-7"/>
    <Float64 name="w_min" valueReference="7" description="lowest rotor speed" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" min="0.0" start="0.0"/>
    <Float64 name="w_max" valueReference="8" description="highest rotor speed" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" min="0.0" start="837.7580409572781"/>
    <Int32 name="layout" valueReference="9" description="rotor layout: 0 = plus, 1 = X (rotor 1 front-right), 2 = X from the front-left rotor (RotorPy&apos;s numbering)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="sample_period" valueReference="10" description="controller sample period" causality="parameter" variability="fixed" declaredType="Time" min="0.0" start="0.02"/>
    <Boolean name="computation_delay" valueReference="11" description="publish each sample&apos;s output one sample later" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="allocation" valueReference="12" description="when the mixer inverse of (f, M) leaves the rotor limits: 0 = each rotor clipped to its limits (the thesis); 1 = moment priority (the moment kept first with the collective closest to f, yaw gives first, then roll and pitch scaled together)" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="position_kp" valueReference="13" description="position PD: tilt command per metre of body-frame position error (rad/m)" causality="parameter" variability="fixed" min="0.0" start="0.32"/>
    <Float64 name="position_kd" valueReference="14" description="position PD: tilt command per m/s of body-frame velocity error (rad.s/m)" causality="parameter" variability="fixed" min="0.0" start="0.11"/>
    <Float64 name="roll_pid" valueReference="15" description="roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha" causality="parameter" variability="fixed" min="0.0" start="6.4 1.1 4.4">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="pitch_pid" valueReference="16" description="pitch PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="6.4 1.1 4.6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="yaw_pid" valueReference="17" description="yaw PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="4.0 0.5 3.5">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="altitude_pid" valueReference="18" description="altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)" causality="parameter" variability="fixed" min="0.0" start="6.0 1.1 4.8">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="integral_limit" valueReference="19" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed" min="0.0" start="0.5 0.5 0.5 2.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="max_tilt" valueReference="20" description="limit (QuadSim&apos;s): largest roll and pitch command, in (0, pi/2)" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" max="1.5707963267948966" start="0.5235987755982988"/>
    <Float64 name="max_thrust" valueReference="21" description="limit (QuadSim&apos;s): largest thrust command, also the altitude PID&apos;s output limit" causality="parameter" variability="fixed" declaredType="Force" min="0.0" start="38.054399999999994"/>
    <Float64 name="x" valueReference="22" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v" valueReference="23" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R" valueReference="24" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Omega" valueReference="25" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="xd" valueReference="26" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="vd" valueReference="27" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ad" valueReference="28" description="desired acceleration (not used by the cascade)" causality="input" variability="continuous" declaredType="Acceleration" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="jd" valueReference="29" description="desired jerk (not used by the cascade)" causality="input" variability="continuous" declaredType="Jerk" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sd" valueReference="30" description="desired snap (not used by the cascade)" causality="input" variability="continuous" declaredType="Snap" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="b1d" valueReference="31" description="desired heading direction (its rate gives the yaw-rate command)" causality="input" variability="continuous" start="1.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="db1d" valueReference="32" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="-0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="d2b1d" valueReference="33" description="second derivative of b1d (not used by the cascade)" causality="input" variability="continuous" declaredType="1/s2" start="-0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="yawd" valueReference="34" description="desired yaw" causality="input" variability="continuous" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="rotor_speed_cmd" valueReference="35" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="f" valueReference="36" description="commanded thrust" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M" valueReference="37" description="commanded body torque" causality="output" variability="continuous" declaredType="Torque">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="f_alloc" valueReference="38" description="thrust the rotor commands produce (f unless the allocation saturated)" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M_alloc" valueReference="39" description="body torque the rotor commands produce (M unless the allocation saturated)" causality="output" variability="continuous" declaredType="Torque">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="rpy_cmd" valueReference="40" description="roll, pitch, yaw commands" causality="output" variability="continuous" declaredType="Angle.deg">
      <Dimension start="3"/>
    </Float64>
    <Boolean name="saturated" valueReference="41" description="a tilt or thrust limit was hit, or the rotor limits did not allow f and M (see allocation)" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="35" dependencies="22 23 24 25 26 27 31 32 34"/>
    <Output valueReference="36" dependencies="22 23 24 25 26 27 31 32 34"/>
    <Output valueReference="37" dependencies="22 23 24 25 26 27 31 32 34"/>
    <Output valueReference="38" dependencies="22 23 24 25 26 27 31 32 34"/>
    <Output valueReference="39" dependencies="22 23 24 25 26 27 31 32 34"/>
    <Output valueReference="40" dependencies="22 23 24 25 26 27 31 32 34"/>
    <Output valueReference="41" dependencies="22 23 24 25 26 27 31 32 34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="39"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
  </ModelStructure>
</fmiModelDescription>
