<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="QuadrotorPlant" guid="{5b0f3c1e-8a27-4d6b-9e41-c2a7d9f06e13}" description="Quadrotor plant: 6-DOF rigid body (RK4, unit quaternion), rotors with thrust and reaction torque, first-order motors, Dryden turbulence with quadratic drag, optional rotor aerodynamics (RotorPy&apos;s rotor drag, translational lift, blade flapping, parasitic drag) and ground effect, sampled noisy sensors. SI units, inertial frame z down." author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="QuadrotorPlant" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="Time">
      <Real quantity="Time" unit="s"/>
    </SimpleType>
    <SimpleType name="AngularVelocity.rpm">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="rpm"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
    </SimpleType>
    <SimpleType name="Torque">
      <Real quantity="Torque" unit="N.m"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="Angle.deg">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="AngularVelocity.deg/s">
      <Real quantity="AngularVelocity" unit="rad/s" displayUnit="deg/s"/>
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
    <SimpleType name="N.s2/rad2">
      <Real unit="N.s2/rad2"/>
    </SimpleType>
    <SimpleType name="N.m.s2/rad2">
      <Real unit="N.m.s2/rad2"/>
    </SimpleType>
    <SimpleType name="Velocity.kn">
      <Real quantity="Velocity" unit="m/s" displayUnit="kn"/>
    </SimpleType>
    <SimpleType name="Length.ft">
      <Real quantity="Length" unit="m" displayUnit="ft"/>
    </SimpleType>
    <SimpleType name="N.s2/m2">
      <Real unit="N.s2/m2"/>
    </SimpleType>
    <SimpleType name="kg/rad">
      <Real unit="kg/rad"/>
    </SimpleType>
    <SimpleType name="kg.m/rad">
      <Real unit="kg.m/rad"/>
    </SimpleType>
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
    <ScalarVariable name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous">
      <Real declaredType="Time" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[1]" valueReference="1" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[2]" valueReference="2" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[3]" valueReference="3" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[4]" valueReference="4" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="force_ext[1]" valueReference="5" description="External force on the centre of mass, inertial frame (z down)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="force_ext[2]" valueReference="6" description="External force on the centre of mass, inertial frame (z down)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="force_ext[3]" valueReference="7" description="External force on the centre of mass, inertial frame (z down)" causality="input" variability="continuous">
      <Real declaredType="Force" unit="N" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_ext[1]" valueReference="8" description="External torque, body frame" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_ext[2]" valueReference="9" description="External torque, body frame" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_ext[3]" valueReference="10" description="External torque, body frame" causality="input" variability="continuous">
      <Real declaredType="Torque" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="11" description="Position, inertial frame (z down)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="12" description="Position, inertial frame (z down)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="13" description="Position, inertial frame (z down)" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="14" description="Velocity, inertial frame" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="15" description="Velocity, inertial frame" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="16" description="Velocity, inertial frame" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="17" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="18" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="19" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="20" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="21" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="22" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="23" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="24" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="25" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q[1]" valueReference="26" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q[2]" valueReference="27" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q[3]" valueReference="28" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="q[4]" valueReference="29" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="rpy[1]" valueReference="30" description="Roll, pitch, yaw (ZYX Euler angles)" causality="output" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy[2]" valueReference="31" description="Roll, pitch, yaw (ZYX Euler angles)" causality="output" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy[3]" valueReference="32" description="Roll, pitch, yaw (ZYX Euler angles)" causality="output" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[1]" valueReference="33" description="Body angular velocity" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[2]" valueReference="34" description="Body angular velocity" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[3]" valueReference="35" description="Body angular velocity" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[1]" valueReference="36" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[2]" valueReference="37" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[3]" valueReference="38" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed[4]" valueReference="39" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[1]" valueReference="40" description="Rotor thrusts cT w^2" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[2]" valueReference="41" description="Rotor thrusts cT w^2" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[3]" valueReference="42" description="Rotor thrusts cT w^2" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_thrust[4]" valueReference="43" description="Rotor thrusts cT w^2" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="thrust" valueReference="44" description="Total thrust along -b3" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wind[1]" valueReference="45" description="Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind[2]" valueReference="46" description="Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind[3]" valueReference="47" description="Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wind_force[1]" valueReference="48" description="Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wind_force[2]" valueReference="49" description="Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wind_force[3]" valueReference="50" description="Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="x_meas[1]" valueReference="51" description="Measured position (sampled every sensor_period, held)" causality="output" variability="discrete">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_meas[2]" valueReference="52" description="Measured position (sampled every sensor_period, held)" causality="output" variability="discrete">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="x_meas[3]" valueReference="53" description="Measured position (sampled every sensor_period, held)" causality="output" variability="discrete">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="v_meas[1]" valueReference="54" description="Measured velocity (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_meas[2]" valueReference="55" description="Measured velocity (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="v_meas[3]" valueReference="56" description="Measured velocity (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[1,1]" valueReference="57" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[1,2]" valueReference="58" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[1,3]" valueReference="59" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[2,1]" valueReference="60" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[2,2]" valueReference="61" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[2,3]" valueReference="62" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[3,1]" valueReference="63" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[3,2]" valueReference="64" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="R_meas[3,3]" valueReference="65" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="rpy_meas[1]" valueReference="66" description="Measured roll, pitch, yaw (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_meas[2]" valueReference="67" description="Measured roll, pitch, yaw (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="rpy_meas[3]" valueReference="68" description="Measured roll, pitch, yaw (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="Omega_meas[1]" valueReference="69" description="Measured body angular velocity (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omega_meas[2]" valueReference="70" description="Measured body angular velocity (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omega_meas[3]" valueReference="71" description="Measured body angular velocity (sampled, held)" causality="output" variability="discrete">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <ScalarVariable name="m" valueReference="72" description="Mass" causality="parameter" variability="fixed">
      <Real declaredType="Mass" unit="kg" start="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,1]" valueReference="73" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.082"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,2]" valueReference="74" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[1,3]" valueReference="75" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,1]" valueReference="76" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,2]" valueReference="77" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.082"/>
    </ScalarVariable>
    <ScalarVariable name="J[2,3]" valueReference="78" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,1]" valueReference="79" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,2]" valueReference="80" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J[3,3]" valueReference="81" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" start="0.149"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="82" description="Gravitational acceleration (along +z, down)" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="0.0" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="83" description="Arm length, centre of mass to rotor axis" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.1857"/>
    </ScalarVariable>
    <ScalarVariable name="cT" valueReference="84" description="Thrust coefficient: T = cT w^2" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/rad2" unit="N.s2/rad2" start="1.355525455359016e-5"/>
    </ScalarVariable>
    <ScalarVariable name="cQ" valueReference="85" description="Reaction-torque coefficient: Q = cQ w^2" causality="parameter" variability="fixed">
      <Real declaredType="N.m.s2/rad2" unit="N.m.s2/rad2" min="0.0" start="2.667280159384542e-7"/>
    </ScalarVariable>
    <ScalarVariable name="w_min" valueReference="86" description="Lowest rotor speed" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="w_max" valueReference="87" description="Highest rotor speed (&gt; w_min)" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm" start="837.7580409572781"/>
    </ScalarVariable>
    <ScalarVariable name="layout" valueReference="88" description="Rotor layout: 0 plus (rotor 1 on +x, 2 on +y), 1 X (rotor 1 front-right, 2 back-right), 2 X from the front-left rotor (1 front-left, 2 front-right: RotorPy&apos;s numbering)" causality="parameter" variability="fixed">
      <Integer min="0" max="2" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="tau_m" valueReference="89" description="Motor time constant; 0 = ideal motor (QuadSim uses 0.076 s)" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="J_r" valueReference="90" description="Rotor moment of inertia about its spin axis (gyroscopic torque); 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="MomentOfInertia" unit="kg.m2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[1]" valueReference="91" description="Initial position" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[2]" valueReference="92" description="Initial position" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x0[3]" valueReference="93" description="Initial position" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v0[1]" valueReference="94" description="Initial velocity" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v0[2]" valueReference="95" description="Initial velocity" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v0[3]" valueReference="96" description="Initial velocity" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rpy0[1]" valueReference="97" description="Initial roll, pitch, yaw" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rpy0[2]" valueReference="98" description="Initial roll, pitch, yaw" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rpy0[3]" valueReference="99" description="Initial roll, pitch, yaw" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega0[1]" valueReference="100" description="Initial body angular velocity" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega0[2]" valueReference="101" description="Initial body angular velocity" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega0[3]" valueReference="102" description="Initial body angular velocity" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="dt" valueReference="103" description="Internal integration step (RK4)" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="wind_enable" valueReference="104" description="Enables the wind (mean plus Dryden turbulence) and its drag force" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="wind_spec" valueReference="105" description="Dryden scale lengths: 0 MIL-F-8785C, 1 MIL-HDBK-1797" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="W20" valueReference="106" description="Wind speed at 20 ft, sets the turbulence intensity (light 15 kn, moderate 30, severe 45)" causality="parameter" variability="fixed">
      <Real declaredType="Velocity.kn" unit="m/s" displayUnit="kn" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="altitude" valueReference="107" description="Altitude for the low-altitude Dryden scales and intensities (up to 1000 ft)" causality="parameter" variability="fixed">
      <Real declaredType="Length.ft" unit="m" displayUnit="ft" min="0.0" max="304.8" start="3.048"/>
    </ScalarVariable>
    <ScalarVariable name="wind_mean[1]" valueReference="108" description="Mean wind, inertial frame" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_mean[2]" valueReference="109" description="Mean wind, inertial frame" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="wind_mean[3]" valueReference="110" description="Mean wind, inertial frame" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="V_min" valueReference="111" description="Lowest airspeed |v - wind_mean| used by the turbulence filters" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="chi[1]" valueReference="112" description="Wind drag coefficients, body axes (thesis eq. 5.6)" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/m2" unit="N.s2/m2" min="0.0" start="0.0061"/>
    </ScalarVariable>
    <ScalarVariable name="chi[2]" valueReference="113" description="Wind drag coefficients, body axes (thesis eq. 5.6)" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/m2" unit="N.s2/m2" min="0.0" start="0.0061"/>
    </ScalarVariable>
    <ScalarVariable name="chi[3]" valueReference="114" description="Wind drag coefficients, body axes (thesis eq. 5.6)" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/m2" unit="N.s2/m2" min="0.0" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="wind_gain" valueReference="115" description="Gain on the wind drag force (the thesis&apos; SR test used 10)" causality="parameter" variability="tunable">
      <Real min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_dist[1]" valueReference="116" description="Constant disturbance torque, body frame" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_dist[2]" valueReference="117" description="Constant disturbance torque, body frame" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="torque_dist[3]" valueReference="118" description="Constant disturbance torque, body frame" causality="parameter" variability="tunable">
      <Real declaredType="Torque" unit="N.m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_x[1]" valueReference="119" description="Position noise amplitude (uniform in [-a, a])" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_x[2]" valueReference="120" description="Position noise amplitude (uniform in [-a, a])" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_x[3]" valueReference="121" description="Position noise amplitude (uniform in [-a, a])" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_v[1]" valueReference="122" description="Velocity noise amplitude" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_v[2]" valueReference="123" description="Velocity noise amplitude" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_v[3]" valueReference="124" description="Velocity noise amplitude" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_rpy[1]" valueReference="125" description="Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_rpy[2]" valueReference="126" description="Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_rpy[3]" valueReference="127" description="Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_Omega[1]" valueReference="128" description="Body-rate noise amplitude" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_Omega[2]" valueReference="129" description="Body-rate noise amplitude" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="noise_Omega[3]" valueReference="130" description="Body-rate noise amplitude" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity.deg/s" unit="rad/s" displayUnit="deg/s" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sensor_period" valueReference="131" description="Sensor sample-and-hold period; 0 samples after every internal step" causality="parameter" variability="fixed">
      <Real declaredType="Time" unit="s" min="0.0" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="seed" valueReference="132" description="Seed of the wind and sensor random streams; set between steps, both streams start again from it" causality="parameter" variability="tunable">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="force_body[1]" valueReference="133" description="Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force_body[2]" valueReference="134" description="Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="force_body[3]" valueReference="135" description="Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="moment_body[1]" valueReference="136" description="Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment_body[2]" valueReference="137" description="Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="moment_body[3]" valueReference="138" description="Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="drag_body[1]" valueReference="139" description="Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi&apos;s drag when the wind is on; 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/m2" unit="N.s2/m2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_body[2]" valueReference="140" description="Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi&apos;s drag when the wind is on; 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/m2" unit="N.s2/m2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="drag_body[3]" valueReference="141" description="Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi&apos;s drag when the wind is on; 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/m2" unit="N.s2/m2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_drag_xy" valueReference="142" description="In-plane rotor drag (H force) -w k_d v_hub at each hub (RotorPy k_d); 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="kg/rad" unit="kg/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_drag_z" valueReference="143" description="Axial rotor drag (induced inflow) -w k_z v_hub,z at each hub (RotorPy k_z); 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="kg/rad" unit="kg/rad" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="translational_lift" valueReference="144" description="Translational lift, thrust + k_h (v_hub,x^2 + v_hub,y^2) per rotor (RotorPy k_h); 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="N.s2/m2" unit="N.s2/m2" min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="flap_moment" valueReference="145" description="Blade-flapping moment k_flap w (v_hub x e3) per rotor, body z down (RotorPy k_flap, whose z is up: -k_flap w (v_hub x e3_up)); 0 = none" causality="parameter" variability="fixed">
      <Real declaredType="kg.m/rad" unit="kg.m/rad" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ground_effect" valueReference="146" description="Ground effect (Cheeseman-Bennett): each rotor&apos;s thrust times 1/(1 - (rotor_radius/(4h))^2), h the hub&apos;s height above the plane z = ground_z, clamped at h &gt;= rotor_radius/2" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="ground_z" valueReference="147" description="Inertial z of the ground plane (z down: the vehicle flies at z &lt; ground_z)" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_radius" valueReference="148" description="Rotor radius, for the ground effect" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="aero_hold" valueReference="149" description="Work the aerodynamics (rotor drag, translational lift, flapping, drag_body, ground effect) out once per internal step, at its start, and hold them over the RK4 stages as the wind is held: cheaper, first order in that wrench; false = at every stage" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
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
      <Unknown index="37" dependencies="2 3 4 5"/>
      <Unknown index="38" dependencies="2 3 4 5"/>
      <Unknown index="39" dependencies="2 3 4 5"/>
      <Unknown index="40" dependencies="2 3 4 5"/>
      <Unknown index="41" dependencies="2 3 4 5"/>
      <Unknown index="42" dependencies="2 3 4 5"/>
      <Unknown index="43" dependencies="2 3 4 5"/>
      <Unknown index="44" dependencies="2 3 4 5"/>
      <Unknown index="45" dependencies="2 3 4 5"/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies=""/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="53" dependencies=""/>
      <Unknown index="54" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="58" dependencies=""/>
      <Unknown index="59" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="63" dependencies=""/>
      <Unknown index="64" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="134" dependencies="2 3 4 5 6 7 8"/>
      <Unknown index="135" dependencies="2 3 4 5 6 7 8"/>
      <Unknown index="136" dependencies="2 3 4 5 6 7 8"/>
      <Unknown index="137" dependencies="2 3 4 5 9 10 11"/>
      <Unknown index="138" dependencies="2 3 4 5 9 10 11"/>
      <Unknown index="139" dependencies="2 3 4 5 9 10 11"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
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
      <Unknown index="49"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="53"/>
      <Unknown index="54"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="63"/>
      <Unknown index="64"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
