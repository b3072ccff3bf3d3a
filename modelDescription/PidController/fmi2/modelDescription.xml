<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PidController" guid="{c31f7a9e-2b48-4d6a-8e05-9f1b6d3a7c24}" description="QuadSim cascaded PID (position PD, roll/pitch/yaw and altitude PID) with the thesis&apos; gains, sampled with zero-order hold; outputs rotor speed commands" author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PidController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="Mass">
      <Real quantity="Mass" unit="kg"/>
    </SimpleType>
    <SimpleType name="MomentOfInertia">
      <Real quantity="MomentOfInertia" unit="kg.m2"/>
    </SimpleType>
    <SimpleType name="Acceleration">
      <Real quantity="Acceleration" unit="m/s2"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="N.s2/rad2">
      <Real unit="N.s2/rad2"/>
    </SimpleType>
    <SimpleType name="N.m.s2/rad2">
      <Real unit="N.m.s2/rad2"/>
    </SimpleType>
    <SimpleType name="AngularVelocity.rpm">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </SimpleType>
    <SimpleType name="Angle.deg">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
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
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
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
    <ScalarVariable name="m" valueReference="1" description="vehicle mass the controller assumes" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" min="0.0" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,1]" valueReference="2" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.082"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,2]" valueReference="3" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,3]" valueReference="4" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,1]" valueReference="5" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,2]" valueReference="6" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.082"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,3]" valueReference="7" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,1]" valueReference="8" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,2]" valueReference="9" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,3]" valueReference="10" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.149"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="11" description="gravitational acceleration" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="12" description="arm length, centre to rotor" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" start="0.1857"/>
    </ScalarVariable>
    <ScalarVariable name="cT" valueReference="13" description="rotor thrust coefficient, T = cT w^2" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/rad2" unit="N.s2/rad2" min="0.0" start="1.355525455359016e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cQ" valueReference="14" description="rotor reaction-torque coefficient, Q = cQ w^2" causality="parameter" variability="fixed">
      <Real declaredType="N.m.s2/rad2" unit="N.m.s2/rad2" min="0.0" start="2.667280159384542e-7"/>
    </ScalarVariable>
    <ScalarVariable name="w_min" valueReference="15" description="lowest rotor speed" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_max" valueReference="16" description="highest rotor speed" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" min="0.0" start="837.7580409572781"/>
    </ScalarVariable>
    <ScalarVariable name="layout" valueReference="17" description="rotor layout: 0 = plus, 1 = X (rotor 1 front-right), 2 = X from the front-left rotor (RotorPy&apos;s numbering)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="sample_period" valueReference="18" description="controller sample period" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="0.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="computation_delay" valueReference="19" description="publish each sample&apos;s output one sample later" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="allocation" valueReference="20" description="when the mixer inverse of (f, M) leaves the rotor limits: 0 = each rotor clipped to its limits (the thesis); 1 = moment priority (the moment kept first with the collective closest to f, yaw gives first, then roll and pitch scaled together)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="position_kp" valueReference="21" description="position PD: tilt command per metre of body-frame position error (rad/m)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.32"/>
    </ScalarVariable>
    <ScalarVariable name="position_kd" valueReference="22" description="position PD: tilt command per m/s of body-frame velocity error (rad.s/m)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.11"/>
    </ScalarVariable>
    <ScalarVariable name="roll_pid[1]" valueReference="23" description="roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha" causality="parameter" variability="fixed">
      <Real min="0.0" start="6.4"/>
    </ScalarVariable>
    <ScalarVariable name="roll_pid[2]" valueReference="24" description="roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="roll_pid[3]" valueReference="25" description="roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha" causality="parameter" variability="fixed">
      <Real min="0.0" start="4.4"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_pid[1]" valueReference="26" description="pitch PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed">
      <Real min="0.0" start="6.4"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_pid[2]" valueReference="27" description="pitch PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="pitch_pid[3]" valueReference="28" description="pitch PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed">
      <Real min="0.0" start="4.6"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_pid[1]" valueReference="29" description="yaw PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed">
      <Real min="0.0" start="4.0"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_pid[2]" valueReference="30" description="yaw PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="yaw_pid[3]" valueReference="31" description="yaw PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed">
      <Real min="0.0" start="3.5"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_pid[1]" valueReference="32" description="altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)" causality="parameter" variability="fixed">
      <Real min="0.0" start="6.0"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_pid[2]" valueReference="33" description="altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)" causality="parameter" variability="fixed">
      <Real min="0.0" start="1.1"/>
    </ScalarVariable>
    <ScalarVariable name="altitude_pid[3]" valueReference="34" description="altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)" causality="parameter" variability="fixed">
      <Real min="0.0" start="4.8"/>
    </ScalarVariable>
    <ScalarVariable name="integral_limit[1]" valueReference="35" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="integral_limit[2]" valueReference="36" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="integral_limit[3]" valueReference="37" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="integral_limit[4]" valueReference="38" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed">
      <Real min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_tilt" valueReference="39" description="limit (QuadSim&apos;s): largest roll and pitch command, in (0, pi/2)" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="max_thrust" valueReference="40" description="limit (QuadSim&apos;s): largest thrust command, also the altitude PID&apos;s output limit" causality="parameter" variability="fixed">
      <Real declaredType="Force" unit="N" min="0.0" start="38.054399999999994"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="41" description="measured position, inertial, z down" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="42" description="measured position, inertial, z down" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="43" description="measured position, inertial, z down" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="44" description="measured inertial velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="45" description="measured inertial velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="46" description="measured inertial velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="47" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="48" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="49" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="50" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="51" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="52" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="53" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="54" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="55" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[1]" valueReference="56" description="measured body angular velocity" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[2]" valueReference="57" description="measured body angular velocity" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[3]" valueReference="58" description="measured body angular velocity" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xd[1]" valueReference="59" description="desired position" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xd[2]" valueReference="60" description="desired position" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xd[3]" valueReference="61" description="desired position" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vd[1]" valueReference="62" description="desired velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vd[2]" valueReference="63" description="desired velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vd[3]" valueReference="64" description="desired velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ad[1]" valueReference="65" description="desired acceleration (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ad[2]" valueReference="66" description="desired acceleration (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ad[3]" valueReference="67" description="desired acceleration (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jd[1]" valueReference="68" description="desired jerk (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jd[2]" valueReference="69" description="desired jerk (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jd[3]" valueReference="70" description="desired jerk (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sd[1]" valueReference="71" description="desired snap (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Snap" unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sd[2]" valueReference="72" description="desired snap (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Snap" unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sd[3]" valueReference="73" description="desired snap (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="Snap" unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b1d[1]" valueReference="74" description="desired heading direction (its rate gives the yaw-rate command)" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="b1d[2]" valueReference="75" description="desired heading direction (its rate gives the yaw-rate command)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b1d[3]" valueReference="76" description="desired heading direction (its rate gives the yaw-rate command)" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[1]" valueReference="77" description="derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s" unit="1/s" start="-0.0"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[2]" valueReference="78" description="derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s" unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[3]" valueReference="79" description="derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s" unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[1]" valueReference="80" description="second derivative of b1d (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2" start="-0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[2]" valueReference="81" description="second derivative of b1d (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[3]" valueReference="82" description="second derivative of b1d (not used by the cascade)" causality="input" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yawd" valueReference="83" description="desired yaw" causality="input" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[1]" valueReference="84" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[2]" valueReference="85" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[3]" valueReference="86" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[4]" valueReference="87" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="f" valueReference="88" description="commanded thrust" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M[1]" valueReference="89" description="commanded body torque" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[2]" valueReference="90" description="commanded body torque" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[3]" valueReference="91" description="commanded body torque" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_alloc" valueReference="92" description="thrust the rotor commands produce (f unless the allocation saturated)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M_alloc[1]" valueReference="93" description="body torque the rotor commands produce (M unless the allocation saturated)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_alloc[2]" valueReference="94" description="body torque the rotor commands produce (M unless the allocation saturated)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_alloc[3]" valueReference="95" description="body torque the rotor commands produce (M unless the allocation saturated)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_cmd[1]" valueReference="96" description="roll, pitch, yaw commands" causality="output" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_cmd[2]" valueReference="97" description="roll, pitch, yaw commands" causality="output" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_cmd[3]" valueReference="98" description="roll, pitch, yaw commands" causality="output" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="99" description="a tilt or thrust limit was hit, or the rotor limits did not allow f and M (see allocation)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="85" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="86" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="87" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="88" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="89" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="90" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="91" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="92" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="93" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="94" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="95" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="96" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="97" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="98" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="99" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
      <Unknown index="100" dependencies="42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 75 76 77 78 79 80 84"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="85"/>
      <Unknown index="86"/>
      <Unknown index="87"/>
      <Unknown index="88"/>
      <Unknown index="89"/>
      <Unknown index="90"/>
      <Unknown index="91"/>
      <Unknown index="92"/>
      <Unknown index="93"/>
      <Unknown index="94"/>
      <Unknown index="95"/>
      <Unknown index="96"/>
      <Unknown index="97"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
