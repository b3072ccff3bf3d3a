<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="QuadrotorPlant" instantiationToken="{5b0f3c1e-8a27-4d6b-9e41-c2a7d9f06e13}" description="Quadrotor plant: 6-DOF rigid body (RK4, unit quaternion), rotors with thrust and reaction torque, first-order motors, Dryden turbulence with quadratic drag, optional rotor aerodynamics (RotorPy&apos;s rotor drag, translational lift, blade flapping, parasitic drag) and ground effect, sampled noisy sensors. SI units, inertial frame z down." author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="QuadrotorPlant" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" fixedInternalStepSize="0.001"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0" offset="0.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721" offset="0.0"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="ft" factor="3.280839895013123" offset="0.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="kn" factor="1.9438444924406046" offset="0.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232" offset="0.0"/>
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
    <Unit name="N.s2/rad2">
      <BaseUnit kg="1" m="1" rad="-2"/>
    </Unit>
    <Unit name="N.m.s2/rad2">
      <BaseUnit kg="1" m="2" rad="-2"/>
    </Unit>
    <Unit name="N.s2/m2">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg/rad">
      <BaseUnit kg="1" rad="-1"/>
    </Unit>
    <Unit name="kg.m/rad">
      <BaseUnit kg="1" m="1" rad="-1"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <Float64Type name="Time" quantity="Time" unit="s"/>
    <Float64Type name="AngularVelocity.rpm" quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
    <Float64Type name="Torque" quantity="Torque" unit="N.m"/>
    <Float64Type name="Length" quantity="Length" unit="m"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="AngularVelocity.deg/s" quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
    <Float64Type name="Mass" quantity="Mass" unit="kg"/>
    <Float64Type name="MomentOfInertia" quantity="MomentOfInertia" unit="kg.m2"/>
    <Float64Type name="Acceleration" quantity="Acceleration" unit="m/s2"/>
    <Float64Type name="N.s2/rad2" unit="N.s2/rad2"/>
    <Float64Type name="N.m.s2/rad2" unit="N.m.s2/rad2"/>
    <Float64Type name="Velocity.kn" quantity="Velocity" unit="m/s" displayUnit="kn"/>
    <Float64Type name="Length.ft" quantity="Length" unit="m" displayUnit="ft"/>
    <Float64Type name="N.s2/m2" unit="N.s2/m2"/>
    <Float64Type name="kg/rad" unit="kg/rad"/>
    <Float64Type name="kg.m/rad" unit="kg.m/rad"/>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Mode changes and steps"/>
    <Category name="logStatusWarning" description="Calls that returned Warning"/>
    <Category name="logStatusDiscard" description="Calls that returned Discard"/>
    <Category name="logStatusError" description="Calls that returned Error"/>
    <Category name="logStatusFatal" description="Calls that returned Fatal"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="30.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" declaredType="Time"/>
    <Float64 name="rotor_speed_cmd[1]" valueReference="1000001" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous" declaredType="AngularVelocity.rpm" start="0.0"/>
    <Float64 name="rotor_speed_cmd[2]" valueReference="1000002" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous" declaredType="AngularVelocity.rpm" start="0.0"/>
    <Float64 name="rotor_speed_cmd[3]" valueReference="1000003" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous" declaredType="AngularVelocity.rpm" start="0.0"/>
    <Float64 name="rotor_speed_cmd[4]" valueReference="1000004" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous" declaredType="AngularVelocity.rpm" start="0.0"/>
    <Float64 name="force_ext[1]" valueReference="1000005" description="External force on the centre of mass, inertial frame (z down)" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
    <Float64 name="force_ext[2]" valueReference="1000006" description="External force on the centre of mass, inertial frame (z down)" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
    <Float64 name="force_ext[3]" valueReference="1000007" description="External force on the centre of mass, inertial frame (z down)" causality="input" variability="continuous" declaredType="Force" start="0.0"/>
    <Float64 name="torque_ext[1]" valueReference="1000008" description="External torque, body frame" causality="input" variability="continuous" declaredType="Torque" start="0.0"/>
    <Float64 name="torque_ext[2]" valueReference="1000009" description="External torque, body frame" causality="input" variability="continuous" declaredType="Torque" start="0.0"/>
    <Float64 name="torque_ext[3]" valueReference="1000010" description="External torque, body frame" causality="input" variability="continuous" declaredType="Torque" start="0.0"/>
    <Float64 name="x[1]" valueReference="1000011" description="Position, inertial frame (z down)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x[2]" valueReference="1000012" description="Position, inertial frame (z down)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="x[3]" valueReference="1000013" description="Position, inertial frame (z down)" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="v[1]" valueReference="1000014" description="Velocity, inertial frame" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="v[2]" valueReference="1000015" description="Velocity, inertial frame" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="v[3]" valueReference="1000016" description="Velocity, inertial frame" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="R[1,1]" valueReference="1000017" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[1,2]" valueReference="1000018" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[1,3]" valueReference="1000019" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[2,1]" valueReference="1000020" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[2,2]" valueReference="1000021" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[2,3]" valueReference="1000022" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[3,1]" valueReference="1000023" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[3,2]" valueReference="1000024" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="R[3,3]" valueReference="1000025" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous"/>
    <Float64 name="q[1]" valueReference="1000026" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous"/>
    <Float64 name="q[2]" valueReference="1000027" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous"/>
    <Float64 name="q[3]" valueReference="1000028" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous"/>
    <Float64 name="q[4]" valueReference="1000029" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous"/>
    <Float64 name="rpy[1]" valueReference="1000030" description="Roll, pitch, yaw (ZYX Euler angles)" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Float64 name="rpy[2]" valueReference="1000031" description="Roll, pitch, yaw (ZYX Euler angles)" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Float64 name="rpy[3]" valueReference="1000032" description="Roll, pitch, yaw (ZYX Euler angles)" causality="output" variability="continuous" declaredType="Angle.deg"/>
    <Float64 name="Omega[1]" valueReference="1000033" description="Body angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="Omega[2]" valueReference="1000034" description="Body angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="Omega[3]" valueReference="1000035" description="Body angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="rotor_speed[1]" valueReference="1000036" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed[2]" valueReference="1000037" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed[3]" valueReference="1000038" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed[4]" valueReference="1000039" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_thrust[1]" valueReference="1000040" description="Rotor thrusts cT w^2" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="rotor_thrust[2]" valueReference="1000041" description="Rotor thrusts cT w^2" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="rotor_thrust[3]" valueReference="1000042" description="Rotor thrusts cT w^2" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="rotor_thrust[4]" valueReference="1000043" description="Rotor thrusts cT w^2" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="thrust" valueReference="1000044" description="Total thrust along -b3" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="wind[1]" valueReference="1000045" description="Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="wind[2]" valueReference="1000046" description="Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="wind[3]" valueReference="1000047" description="Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="wind_force[1]" valueReference="1000048" description="Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="wind_force[2]" valueReference="1000049" description="Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="wind_force[3]" valueReference="1000050" description="Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="x_meas[1]" valueReference="1000051" description="Measured position (sampled every sensor_period, held)" causality="output" variability="discrete" declaredType="Length"/>
    <Float64 name="x_meas[2]" valueReference="1000052" description="Measured position (sampled every sensor_period, held)" causality="output" variability="discrete" declaredType="Length"/>
    <Float64 name="x_meas[3]" valueReference="1000053" description="Measured position (sampled every sensor_period, held)" causality="output" variability="discrete" declaredType="Length"/>
    <Float64 name="v_meas[1]" valueReference="1000054" description="Measured velocity (sampled, held)" causality="output" variability="discrete" declaredType="Velocity"/>
    <Float64 name="v_meas[2]" valueReference="1000055" description="Measured velocity (sampled, held)" causality="output" variability="discrete" declaredType="Velocity"/>
    <Float64 name="v_meas[3]" valueReference="1000056" description="Measured velocity (sampled, held)" causality="output" variability="discrete" declaredType="Velocity"/>
    <Float64 name="R_meas[1,1]" valueReference="1000057" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[1,2]" valueReference="1000058" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[1,3]" valueReference="1000059" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[2,1]" valueReference="1000060" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[2,2]" valueReference="1000061" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[2,3]" valueReference="1000062" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[3,1]" valueReference="1000063" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[3,2]" valueReference="1000064" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="R_meas[3,3]" valueReference="1000065" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete"/>
    <Float64 name="rpy_meas[1]" valueReference="1000066" description="Measured roll, pitch, yaw (sampled, held)" causality="output" variability="discrete" declaredType="Angle.deg"/>
    <Float64 name="rpy_meas[2]" valueReference="1000067" description="Measured roll, pitch, yaw (sampled, held)" causality="output" variability="discrete" declaredType="Angle.deg"/>
    <Float64 name="rpy_meas[3]" valueReference="1000068" description="Measured roll, pitch, yaw (sampled, held)" causality="output" variability="discrete" declaredType="Angle.deg"/>
    <Float64 name="Omega_meas[1]" valueReference="1000069" description="Measured body angular velocity (sampled, held)" causality="output" variability="discrete" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="Omega_meas[2]" valueReference="1000070" description="Measured body angular velocity (sampled, held)" causality="output" variability="discrete" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="Omega_meas[3]" valueReference="1000071" description="Measured body angular velocity (sampled, held)" causality="output" variability="discrete" declaredType="AngularVelocity.deg/s"/>
    <Float64 name="m" valueReference="1000072" description="Mass" causality="parameter" variability="fixed" declaredType="Mass" start="1.5"/>
    <Float64 name="J[1,1]" valueReference="1000073" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.082"/>
    <Float64 name="J[1,2]" valueReference="1000074" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[1,3]" valueReference="1000075" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[2,1]" valueReference="1000076" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[2,2]" valueReference="1000077" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.082"/>
    <Float64 name="J[2,3]" valueReference="1000078" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[3,1]" valueReference="1000079" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[3,2]" valueReference="1000080" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.0"/>
    <Float64 name="J[3,3]" valueReference="1000081" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.149"/>
    <Float64 name="g" valueReference="1000082" description="Gravitational acceleration (along +z, down)" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="9.81"/>
    <Float64 name="d" valueReference="1000083" description="Arm length, centre of mass to rotor axis" causality="parameter" variability="fixed" declaredType="Length" start="0.1857"/>
    <Float64 name="cT" valueReference="1000084" description="Thrust coefficient: T = cT w^2" causality="parameter" variability="fixed" declaredType="N.s2/rad2" start="1.355525455359016e-5"/>
    <Float64 name="cQ" valueReference="1000085" description="Reaction-torque coefficient: Q = cQ w^2" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.0" start="2.667280159384542e-7"/>
    <Float64 name="w_min" valueReference="1000086" description="Lowest rotor speed" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" min="0.0" start="0.0"/>
    <Float64 name="w_max" valueReference="1000087" description="Highest rotor speed (&gt; w_min)" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" start="837.7580409572781"/>
    <Int32 name="layout" valueReference="1000088" description="Rotor layout: 0 plus (rotor 1 on +x, 2 on +y), 1 X (rotor 1 front-right, 2 back-right), 2 X from the front-left rotor (1 front-left, 2 front-right: RotorPy&apos;s numbering)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="tau_m" valueReference="1000089" description="Motor time constant; 0 = ideal motor (QuadSim uses 0.076 s)" causality="parameter" variability="fixed" declaredType="Time" min="0.0" start="0.0"/>
    <Float64 name="J_r" valueReference="1000090" description="Rotor moment of inertia about its spin axis (gyroscopic torque); 0 = none" causality="parameter" variability="fixed" declaredType="MomentOfInertia" min="0.0" start="0.0"/>
    <Float64 name="x0[1]" valueReference="1000091" description="Initial position" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="x0[2]" valueReference="1000092" description="Initial position" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="x0[3]" valueReference="1000093" description="Initial position" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="v0[1]" valueReference="1000094" description="Initial velocity" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0"/>
    <Float64 name="v0[2]" valueReference="1000095" description="Initial velocity" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0"/>
    <Float64 name="v0[3]" valueReference="1000096" description="Initial velocity" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0"/>
    <Float64 name="rpy0[1]" valueReference="1000097" description="Initial roll, pitch, yaw" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="rpy0[2]" valueReference="1000098" description="Initial roll, pitch, yaw" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="rpy0[3]" valueReference="1000099" description="Initial roll, pitch, yaw" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="Omega0[1]" valueReference="1000100" description="Initial body angular velocity" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" start="0.0"/>
    <Float64 name="Omega0[2]" valueReference="1000101" description="Initial body angular velocity" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" start="0.0"/>
    <Float64 name="Omega0[3]" valueReference="1000102" description="Initial body angular velocity" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" start="0.0"/>
    <Float64 name="dt" valueReference="1000103" description="Internal integration step (RK4)" causality="parameter" variability="fixed" declaredType="Time" start="0.001"/>
    <Boolean name="wind_enable" valueReference="1000104" description="Enables the wind (mean plus Dryden turbulence) and its drag force" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="wind_spec" valueReference="1000105" description="Dryden scale lengths: 0 MIL-F-8785C, 1 MIL-HDBK-1797" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="W20" valueReference="1000106" description="Wind speed at 20 ft, sets the turbulence intensity (light 15 kn, moderate 30, severe 45)" causality="parameter" variability="fixed" declaredType="Velocity.kn" min="0.0" start="0.0"/>
    <Float64 name="altitude" valueReference="1000107" description="Altitude for the low-altitude Dryden scales and intensities (up to 1000 ft)" causality="parameter" variability="fixed" declaredType="Length.ft" min="0.0" max="304.8" start="3.048"/>
    <Float64 name="wind_mean[1]" valueReference="1000108" description="Mean wind, inertial frame" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0"/>
    <Float64 name="wind_mean[2]" valueReference="1000109" description="Mean wind, inertial frame" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0"/>
    <Float64 name="wind_mean[3]" valueReference="1000110" description="Mean wind, inertial frame" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0"/>
    <Float64 name="V_min" valueReference="1000111" description="Lowest airspeed |v - wind_mean| used by the turbulence filters" causality="parameter" variability="fixed" declaredType="Velocity" start="1.0"/>
    <Float64 name="chi[1]" valueReference="1000112" description="Wind drag coefficients, body axes (thesis eq. 5.6)" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0061"/>
    <Float64 name="chi[2]" valueReference="1000113" description="Wind drag coefficients, body axes (thesis eq. 5.6)" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0061"/>
    <Float64 name="chi[3]" valueReference="1000114" description="Wind drag coefficients, body axes (thesis eq. 5.6)" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.025"/>
    <Float64 name="wind_gain" valueReference="1000115" description="Gain on the wind drag force (the thesis&apos; SR test used 10)" causality="parameter" variability="tunable" min="0.0" start="1.0"/>
    <Float64 name="torque_dist[1]" valueReference="1000116" description="Constant disturbance torque, body frame" causality="parameter" variability="tunable" declaredType="Torque" start="0.0"/>
    <Float64 name="torque_dist[2]" valueReference="1000117" description="Constant disturbance torque, body frame" causality="parameter" variability="tunable" declaredType="Torque" start="0.0"/>
    <Float64 name="torque_dist[3]" valueReference="1000118" description="Constant disturbance torque, body frame" causality="parameter" variability="tunable" declaredType="Torque" start="0.0"/>
    <Float64 name="noise_x[1]" valueReference="1000119" description="Position noise amplitude (uniform in [-a, a])" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="noise_x[2]" valueReference="1000120" description="Position noise amplitude (uniform in [-a, a])" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="noise_x[3]" valueReference="1000121" description="Position noise amplitude (uniform in [-a, a])" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.0"/>
    <Float64 name="noise_v[1]" valueReference="1000122" description="Velocity noise amplitude" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="0.0"/>
    <Float64 name="noise_v[2]" valueReference="1000123" description="Velocity noise amplitude" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="0.0"/>
    <Float64 name="noise_v[3]" valueReference="1000124" description="Velocity noise amplitude" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="0.0"/>
    <Float64 name="noise_rpy[1]" valueReference="1000125" description="Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="noise_rpy[2]" valueReference="1000126" description="Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="noise_rpy[3]" valueReference="1000127" description="Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" start="0.0"/>
    <Float64 name="noise_Omega[1]" valueReference="1000128" description="Body-rate noise amplitude" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="noise_Omega[2]" valueReference="1000129" description="Body-rate noise amplitude" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="noise_Omega[3]" valueReference="1000130" description="Body-rate noise amplitude" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0"/>
    <Float64 name="sensor_period" valueReference="1000131" description="Sensor sample-and-hold period; 0 samples after every internal step" causality="parameter" variability="fixed" declaredType="Time" min="0.0" start="0.02"/>
    <Int32 name="seed" valueReference="1000132" description="Seed of the wind and sensor random streams; set between steps, both streams start again from it" causality="parameter" variability="tunable" start="1"/>
    <Float64 name="force_body[1]" valueReference="1000133" description="Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="force_body[2]" valueReference="1000134" description="Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="force_body[3]" valueReference="1000135" description="Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="moment_body[1]" valueReference="1000136" description="Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="moment_body[2]" valueReference="1000137" description="Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="moment_body[3]" valueReference="1000138" description="Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="drag_body[1]" valueReference="1000139" description="Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi&apos;s drag when the wind is on; 0 = none" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0"/>
    <Float64 name="drag_body[2]" valueReference="1000140" description="Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi&apos;s drag when the wind is on; 0 = none" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0"/>
    <Float64 name="drag_body[3]" valueReference="1000141" description="Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi&apos;s drag when the wind is on; 0 = none" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0"/>
    <Float64 name="rotor_drag_xy" valueReference="1000142" description="In-plane rotor drag (H force) -w k_d v_hub at each hub (RotorPy k_d); 0 = none" causality="parameter" variability="fixed" declaredType="kg/rad" min="0.0" start="0.0"/>
    <Float64 name="rotor_drag_z" valueReference="1000143" description="Axial rotor drag (induced inflow) -w k_z v_hub,z at each hub (RotorPy k_z); 0 = none" causality="parameter" variability="fixed" declaredType="kg/rad" min="0.0" start="0.0"/>
    <Float64 name="translational_lift" valueReference="1000144" description="Translational lift, thrust + k_h (v_hub,x^2 + v_hub,y^2) per rotor (RotorPy k_h); 0 = none" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0"/>
    <Float64 name="flap_moment" valueReference="1000145" description="Blade-flapping moment k_flap w (v_hub x e3) per rotor, body z down (RotorPy k_flap, whose z is up: -k_flap w (v_hub x e3_up)); 0 = none" causality="parameter" variability="fixed" declaredType="kg.m/rad" start="0.0"/>
    <Boolean name="ground_effect" valueReference="1000146" description="Ground effect (Cheeseman-Bennett): each rotor&apos;s thrust times 1/(1 - (rotor_radius/(4h))^2), h the hub&apos;s height above the plane z = ground_z, clamped at h &gt;= rotor_radius/2" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="ground_z" valueReference="1000147" description="Inertial z of the ground plane (z down: the vehicle flies at z &lt; ground_z)" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="rotor_radius" valueReference="1000148" description="Rotor radius, for the ground effect" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.1"/>
    <Boolean name="aero_hold" valueReference="1000149" description="Work the aerodynamics (rotor drag, translational lift, flapping, drag_body, ground effect) out once per internal step, at its start, and hold them over the RK4 stages as the wind is held: cheaper, first order in that wrench; false = at every stage" causality="parameter" variability="fixed" start="false"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1000011" dependencies=""/>
    <Output valueReference="1000012" dependencies=""/>
    <Output valueReference="1000013" dependencies=""/>
    <Output valueReference="1000014" dependencies=""/>
    <Output valueReference="1000015" dependencies=""/>
    <Output valueReference="1000016" dependencies=""/>
    <Output valueReference="1000017" dependencies=""/>
    <Output valueReference="1000018" dependencies=""/>
    <Output valueReference="1000019" dependencies=""/>
    <Output valueReference="1000020" dependencies=""/>
    <Output valueReference="1000021" dependencies=""/>
    <Output valueReference="1000022" dependencies=""/>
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
    <Output valueReference="1000036" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000037" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000038" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000039" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000040" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000041" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000042" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000043" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000044" dependencies="1000001 1000002 1000003 1000004"/>
    <Output valueReference="1000045" dependencies=""/>
    <Output valueReference="1000046" dependencies=""/>
    <Output valueReference="1000047" dependencies=""/>
    <Output valueReference="1000048" dependencies=""/>
    <Output valueReference="1000049" dependencies=""/>
    <Output valueReference="1000050" dependencies=""/>
    <Output valueReference="1000051" dependencies=""/>
    <Output valueReference="1000052" dependencies=""/>
    <Output valueReference="1000053" dependencies=""/>
    <Output valueReference="1000054" dependencies=""/>
    <Output valueReference="1000055" dependencies=""/>
    <Output valueReference="1000056" dependencies=""/>
    <Output valueReference="1000057" dependencies=""/>
    <Output valueReference="1000058" dependencies=""/>
    <Output valueReference="1000059" dependencies=""/>
    <Output valueReference="1000060" dependencies=""/>
    <Output valueReference="1000061" dependencies=""/>
    <Output valueReference="1000062" dependencies=""/>
    <Output valueReference="1000063" dependencies=""/>
    <Output valueReference="1000064" dependencies=""/>
    <Output valueReference="1000065" dependencies=""/>
    <Output valueReference="1000066" dependencies=""/>
    <Output valueReference="1000067" dependencies=""/>
    <Output valueReference="1000068" dependencies=""/>
    <Output valueReference="1000069" dependencies=""/>
    <Output valueReference="1000070" dependencies=""/>
    <Output valueReference="1000071" dependencies=""/>
    <Output valueReference="1000133" dependencies="1000001 1000002 1000003 1000004 1000005 1000006 1000007"/>
    <Output valueReference="1000134" dependencies="1000001 1000002 1000003 1000004 1000005 1000006 1000007"/>
    <Output valueReference="1000135" dependencies="1000001 1000002 1000003 1000004 1000005 1000006 1000007"/>
    <Output valueReference="1000136" dependencies="1000001 1000002 1000003 1000004 1000008 1000009 1000010"/>
    <Output valueReference="1000137" dependencies="1000001 1000002 1000003 1000004 1000008 1000009 1000010"/>
    <Output valueReference="1000138" dependencies="1000001 1000002 1000003 1000004 1000008 1000009 1000010"/>
    <InitialUnknown valueReference="1000011"/>
    <InitialUnknown valueReference="1000012"/>
    <InitialUnknown valueReference="1000013"/>
    <InitialUnknown valueReference="1000014"/>
    <InitialUnknown valueReference="1000015"/>
    <InitialUnknown valueReference="1000016"/>
    <InitialUnknown valueReference="1000017"/>
    <InitialUnknown valueReference="1000018"/>
    <InitialUnknown valueReference="1000019"/>
    <InitialUnknown valueReference="1000020"/>
    <InitialUnknown valueReference="1000021"/>
    <InitialUnknown valueReference="1000022"/>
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
    <InitialUnknown valueReference="1000048"/>
    <InitialUnknown valueReference="1000049"/>
    <InitialUnknown valueReference="1000050"/>
    <InitialUnknown valueReference="1000051"/>
    <InitialUnknown valueReference="1000052"/>
    <InitialUnknown valueReference="1000053"/>
    <InitialUnknown valueReference="1000054"/>
    <InitialUnknown valueReference="1000055"/>
    <InitialUnknown valueReference="1000056"/>
    <InitialUnknown valueReference="1000057"/>
    <InitialUnknown valueReference="1000058"/>
    <InitialUnknown valueReference="1000059"/>
    <InitialUnknown valueReference="1000060"/>
    <InitialUnknown valueReference="1000061"/>
    <InitialUnknown valueReference="1000062"/>
    <InitialUnknown valueReference="1000063"/>
    <InitialUnknown valueReference="1000064"/>
    <InitialUnknown valueReference="1000065"/>
    <InitialUnknown valueReference="1000066"/>
    <InitialUnknown valueReference="1000067"/>
    <InitialUnknown valueReference="1000068"/>
    <InitialUnknown valueReference="1000069"/>
    <InitialUnknown valueReference="1000070"/>
    <InitialUnknown valueReference="1000071"/>
    <InitialUnknown valueReference="1000133"/>
    <InitialUnknown valueReference="1000134"/>
    <InitialUnknown valueReference="1000135"/>
    <InitialUnknown valueReference="1000136"/>
    <InitialUnknown valueReference="1000137"/>
    <InitialUnknown valueReference="1000138"/>
  </ModelStructure>
</fmiModelDescription>
