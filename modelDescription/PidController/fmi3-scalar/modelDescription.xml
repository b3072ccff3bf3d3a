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
    <Float64 name="m" valueReference="1000001" description="vehicle mass the controller assumes" causality="parameter" variability="fixed" declaredType="Mass" min="0.0" start="1.5"/>
    <Float64 name="J[1,1]" valueReference="1000002" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.082"/>
    <Float64 name="J[1,2]" valueReference="1000003" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[1,3]" valueReference="1000004" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[2,1]" valueReference="1000005" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[2,2]" valueReference="1000006" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.082"/>
    <Float64 name="J[2,3]" valueReference="1000007" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[3,1]" valueReference="1000008" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[3,2]" valueReference="1000009" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[3,3]" valueReference="1000010" description="inertia the controller assumes, body axes, row-major" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.149"/>
    <Float64 name="g" valueReference="1000011" description="gravitational acceleration" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="9.81"/>
    <Float64 name="d" valueReference="1000012" description="arm length, centre to rotor" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.1857"/>
    <Float64 name="cT" valueReference="1000013" description="rotor thrust coefficient, T = cT w^2" causality="parameter" variability="fixed" declaredType="N.s2/rad2" min="0.0" start="1.355525455359016e-5"/>
    <Float64 name="cQ" valueReference="1000014" description="rotor reaction-torque coefficient, Q = cQ w^2" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.0" start="2.667280159384542e-7"/>
    <Float64 name="w_min" valueReference="1000015" description="lowest rotor speed" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" min="0.0" start="0.0"/>
    <Float64 name="w_max" valueReference="1000016" description="highest rotor speed" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" min="0.0" start="837.7580409572781"/>
    <Int32 name="layout" valueReference="1000017" description="rotor layout: 0 = plus, 1 = X (rotor 1 front-right), 2 = X from the front-left rotor (RotorPy&apos;s numbering)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="sample_period" valueReference="1000018" description="controller sample period" causality="parameter" variability="fixed" declaredType="Time" min="0.0" start="0.02"/>
    <Boolean name="computation_delay" valueReference="1000019" description="publish each sample&apos;s output one sample later" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="allocation" valueReference="1000020" description="when the mixer inverse of (f, M) leaves the rotor limits: 0 = each rotor clipped to its limits (the thesis); 1 = moment priority (the moment kept first with the collective closest to f, yaw gives first, then roll and pitch scaled together)" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="position_kp" valueReference="1000021" description="position PD: tilt command per metre of body-frame position error (rad/m)" causality="parameter" variability="fixed" min="0.0" start="0.32"/>
    <Float64 name="position_kd" valueReference="1000022" description="position PD: tilt command per m/s of body-frame velocity error (rad.s/m)" causality="parameter" variability="fixed" min="0.0" start="0.11"/>
    <Float64 name="roll_pid[1]" valueReference="1000023" description="roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha" causality="parameter" variability="fixed" min="0.0" start="6.4"/>
    <Float64 name="roll_pid[2]" valueReference="1000024" description="roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha" causality="parameter" variability="fixed" min="0.0" start="1.1"/>
    <Float64 name="roll_pid[3]" valueReference="1000025" description="roll PID (kp, ki, kd), output a body angular-acceleration command, M = J alpha" causality="parameter" variability="fixed" min="0.0" start="4.4"/>
    <Float64 name="pitch_pid[1]" valueReference="1000026" description="pitch PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="6.4"/>
    <Float64 name="pitch_pid[2]" valueReference="1000027" description="pitch PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="1.1"/>
    <Float64 name="pitch_pid[3]" valueReference="1000028" description="pitch PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="4.6"/>
    <Float64 name="yaw_pid[1]" valueReference="1000029" description="yaw PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="4.0"/>
    <Float64 name="yaw_pid[2]" valueReference="1000030" description="yaw PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="0.5"/>
    <Float64 name="yaw_pid[3]" valueReference="1000031" description="yaw PID (kp, ki, kd), output a body angular-acceleration command" causality="parameter" variability="fixed" min="0.0" start="3.5"/>
    <Float64 name="altitude_pid[1]" valueReference="1000032" description="altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)" causality="parameter" variability="fixed" min="0.0" start="6.0"/>
    <Float64 name="altitude_pid[2]" valueReference="1000033" description="altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)" causality="parameter" variability="fixed" min="0.0" start="1.1"/>
    <Float64 name="altitude_pid[3]" valueReference="1000034" description="altitude PID (kp, ki, kd), output a vertical acceleration around hover, f = m (g + u)" causality="parameter" variability="fixed" min="0.0" start="4.8"/>
    <Float64 name="integral_limit[1]" valueReference="1000035" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed" min="0.0" start="0.5"/>
    <Float64 name="integral_limit[2]" valueReference="1000036" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed" min="0.0" start="0.5"/>
    <Float64 name="integral_limit[3]" valueReference="1000037" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed" min="0.0" start="0.5"/>
    <Float64 name="integral_limit[4]" valueReference="1000038" description="limit (QuadSim&apos;s anti-windup): bounds on the integrals of the roll, pitch, yaw (rad.s) and altitude (m.s) PIDs" causality="parameter" variability="fixed" min="0.0" start="2.0"/>
    <Float64 name="max_tilt" valueReference="1000039" description="limit (QuadSim&apos;s): largest roll and pitch command, in (0, pi/2)" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" max="1.5707963267948966" start="0.5235987755982988"/>
    <Float64 name="max_thrust" valueReference="1000040" description="limit (QuadSim&apos;s): largest thrust command, also the altitude PID&apos;s output limit" causality="parameter" variability="fixed" declaredType="Force" min="0.0" start="38.054399999999994"/>
    <Float64 name="x[1]" valueReference="1000041" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="x[2]" valueReference="1000042" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="x[3]" valueReference="1000043" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="v[1]" valueReference="1000044" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="v[2]" valueReference="1000045" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="v[3]" valueReference="1000046" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="R[1,1]" valueReference="1000047" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="R[1,2]" valueReference="1000048" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[1,3]" valueReference="1000049" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[2,1]" valueReference="1000050" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[2,2]" valueReference="1000051" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="R[2,3]" valueReference="1000052" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[3,1]" valueReference="1000053" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[3,2]" valueReference="1000054" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[3,3]" valueReference="1000055" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="Omega[1]" valueReference="1000056" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="Omega[2]" valueReference="1000057" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="Omega[3]" valueReference="1000058" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="xd[1]" valueReference="1000059" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="xd[2]" valueReference="1000060" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="xd[3]" valueReference="1000061" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="vd[1]" valueReference="1000062" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="vd[2]" valueReference="1000063" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="vd[3]" valueReference="1000064" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="ad[1]" valueReference="1000065" description="desired acceleration (not used by the cascade)" causality="input" variability="continuous" declaredType="Acceleration" start="0.0"/>
    <Float64 name="ad[2]" valueReference="1000066" description="desired acceleration (not used by the cascade)" causality="input" variability="continuous" declaredType="Acceleration" start="0.0"/>
    <Float64 name="ad[3]" valueReference="1000067" description="desired acceleration (not used by the cascade)" causality="input" variability="continuous" declaredType="Acceleration" start="0.0"/>
    <Float64 name="jd[1]" valueReference="1000068" description="desired jerk (not used by the cascade)" causality="input" variability="continuous" declaredType="Jerk" start="0.0"/>
    <Float64 name="jd[2]" valueReference="1000069" description="desired jerk (not used by the cascade)" causality="input" variability="continuous" declaredType="Jerk" start="0.0"/>
    <Float64 name="jd[3]" valueReference="1000070" description="desired jerk (not used by the cascade)" causality="input" variability="continuous" declaredType="Jerk" start="0.0"/>
    <Float64 name="sd[1]" valueReference="1000071" description="desired snap (not used by the cascade)" causality="input" variability="continuous" declaredType="Snap" start="0.0"/>
    <Float64 name="sd[2]" valueReference="1000072" description="desired snap (not used by the cascade)" causality="input" variability="continuous" declaredType="Snap" start="0.0"/>
    <Float64 name="sd[3]" valueReference="1000073" description="desired snap (not used by the cascade)" causality="input" variability="continuous" declaredType="Snap" start="0.0"/>
    <Float64 name="b1d[1]" valueReference="1000074" description="desired heading direction (its rate gives the yaw-rate command)" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="b1d[2]" valueReference="1000075" description="desired heading direction (its rate gives the yaw-rate command)" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="b1d[3]" valueReference="1000076" description="desired heading direction (its rate gives the yaw-rate command)" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="db1d[1]" valueReference="1000077" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="-0.0"/>
    <Float64 name="db1d[2]" valueReference="1000078" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="0.0"/>
    <Float64 name="db1d[3]" valueReference="1000079" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="0.0"/>
    <Float64 name="d2b1d[1]" valueReference="1000080" description="second derivative of b1d (not used by the cascade)" causality="input" variability="continuous" declaredType="1/s2" start="-0.0"/>
    <Float64 name="d2b1d[2]" valueReference="1000081" description="second derivative of b1d (not used by the cascade)" causality="input" variability="continuous" declaredType="1/s2" start="0.0"/>
    <Float64 name="d2b1d[3]" valueReference="1000082" description="second derivative of b1d (not used by the cascade)" causality="input" variability="continuous" declaredType="1/s2" start="0.0"/>
    <Float64 name="yawd" valueReference="1000083" description="desired yaw" causality="input" variability="continuous" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="rotor_speed_cmd[1]" valueReference="1000084" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed_cmd[2]" valueReference="1000085" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed_cmd[3]" valueReference="1000086" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed_cmd[4]" valueReference="1000087" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="f" valueReference="1000088" description="commanded thrust" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M[1]" valueReference="1000089" description="commanded body torque" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M[2]" valueReference="1000090" description="commanded body torque" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M[3]" valueReference="1000091" description="commanded body torque" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="f_alloc" valueReference="1000092" description="thrust the rotor commands produce (f unless the allocation saturated)" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M_alloc[1]" valueReference="1000093" description="body torque the rotor commands produce (M unless the allocation saturated)" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M_alloc[2]" valueReference="1000094" description="body torque the rotor commands produce (M unless the allocation saturated)" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M_alloc[3]" valueReference="1000095" description="body torque the rotor commands produce (M unless the allocation saturated)" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="rpy_cmd[1]" valueReference="1000096" description="roll, pitch, yaw commands" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Float64 name="rpy_cmd[2]" valueReference="1000097" description="roll, pitch, yaw commands" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Float64 name="rpy_cmd[3]" valueReference="1000098" description="roll, pitch, yaw commands" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Boolean name="saturated" valueReference="1000099" description="a tilt or thrust limit was hit, or the rotor limits did not allow f and M (see allocation)" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1000084" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000085" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000086" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000087" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000088" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000089" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000090" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000091" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000092" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000093" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000094" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000095" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000096" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000097" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000098" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <Output valueReference="1000099" dependencies="1000041 1000042 1000043 1000044 1000045 1000046 1000047 1000048 1000049 1000050 1000051 1000052 1000053 1000054 1000055 1000056 1000057 1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000074 1000075 1000076 1000077 1000078 1000079 1000083"/>
    <InitialUnknown valueReference="1000084"/>
    <InitialUnknown valueReference="1000085"/>
    <InitialUnknown valueReference="1000086"/>
    <InitialUnknown valueReference="1000087"/>
    <InitialUnknown valueReference="1000088"/>
    <InitialUnknown valueReference="1000089"/>
    <InitialUnknown valueReference="1000090"/>
    <InitialUnknown valueReference="1000091"/>
    <InitialUnknown valueReference="1000092"/>
    <InitialUnknown valueReference="1000093"/>
    <InitialUnknown valueReference="1000094"/>
    <InitialUnknown valueReference="1000095"/>
    <InitialUnknown valueReference="1000096"/>
    <InitialUnknown valueReference="1000097"/>
    <InitialUnknown valueReference="1000098"/>
    <InitialUnknown valueReference="1000099"/>
  </ModelStructure>
</fmiModelDescription>
