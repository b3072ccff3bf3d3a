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
    <Float64 name="rotor_speed_cmd" valueReference="1" description="Commanded rotor speeds, clamped to [w_min, w_max]" causality="input" variability="continuous" declaredType="AngularVelocity.rpm" start="0.0 0.0 0.0 0.0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="force_ext" valueReference="2" description="External force on the centre of mass, inertial frame (z down)" causality="input" variability="continuous" declaredType="Force" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="torque_ext" valueReference="3" description="External torque, body frame" causality="input" variability="continuous" declaredType="Torque" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="x" valueReference="4" description="Position, inertial frame (z down)" causality="output" variability="continuous" declaredType="Length">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v" valueReference="5" description="Velocity, inertial frame" causality="output" variability="continuous" declaredType="Velocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R" valueReference="6" description="Rotation matrix body to inertial, row-major" causality="output" variability="continuous">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="q" valueReference="7" description="Attitude quaternion (w, x, y, z), body to inertial" causality="output" variability="continuous">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="rpy" valueReference="8" description="Roll, pitch, yaw (ZYX Euler angles)" causality="output" variability="continuous" declaredType="Angle.deg">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Omega" valueReference="9" description="Body angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity.deg/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="rotor_speed" valueReference="10" description="Actual rotor speeds (the clamped command when tau_m = 0)" causality="output" variability="continuous" declaredType="AngularVelocity.rpm">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="rotor_thrust" valueReference="11" description="Rotor thrusts cT w^2" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="thrust" valueReference="12" description="Total thrust along -b3" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="wind" valueReference="13" description="Wind velocity (mean plus Dryden turbulence), inertial frame; 0 when wind is disabled" causality="output" variability="continuous" declaredType="Velocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="wind_force" valueReference="14" description="Wind drag force -wind_gain*chi*sgn(Vrel)*Vrel^2, body frame" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="x_meas" valueReference="15" description="Measured position (sampled every sensor_period, held)" causality="output" variability="discrete" declaredType="Length">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v_meas" valueReference="16" description="Measured velocity (sampled, held)" causality="output" variability="discrete" declaredType="Velocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R_meas" valueReference="17" description="Rotation matrix of the measured roll, pitch, yaw, row-major" causality="output" variability="discrete">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="rpy_meas" valueReference="18" description="Measured roll, pitch, yaw (sampled, held)" causality="output" variability="discrete" declaredType="Angle.deg">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Omega_meas" valueReference="19" description="Measured body angular velocity (sampled, held)" causality="output" variability="discrete" declaredType="AngularVelocity.deg/s">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="m" valueReference="20" description="Mass" causality="parameter" variability="fixed" declaredType="Mass" start="1.5"/>
    <Float64 name="J" valueReference="21" description="Inertia about the centre of mass, body axes, row-major; symmetric positive definite" causality="parameter" variability="fixed" declaredType="MomentOfInertia" start="0.082 0.0 0.0 0.0 0.082 0.0 0.0 0.0 0.149">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="g" valueReference="22" description="Gravitational acceleration (along +z, down)" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="9.81"/>
    <Float64 name="d" valueReference="23" description="Arm length, centre of mass to rotor axis" causality="parameter" variability="fixed" declaredType="Length" start="0.1857"/>
    <Float64 name="cT" valueReference="24" description="Thrust coefficient: T = cT w^2" causality="parameter" variability="fixed" declaredType="N.s2/rad2" start="1.355525455359016e-5"/>
    <Float64 name="cQ" valueReference="25" description="Reaction-torque coefficient: Q = cQ w^2" causality="parameter" variability="fixed" declaredType="N.m.s2/rad2" min="0.0" start="2.667280159384542e-7"/>
    <Float64 name="w_min" valueReference="26" description="Lowest rotor speed" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" min="0.0" start="0.0"/>
    <Float64 name="w_max" valueReference="27" description="Highest rotor speed (&gt; w_min)" causality="parameter" variability="fixed" declaredType="AngularVelocity.rpm" start="837.7580409572781"/>
    <Int32 name="layout" valueReference="28" description="Rotor layout: 0 plus (rotor 1 on +x, 2 on +y), 1 X (rotor 1 front-right, 2 back-right), 2 X from the front-left rotor (1 front-left, 2 front-right: RotorPy&apos;s numbering)" causality="parameter" variability="fixed" min="0" max="2" start="0"/>
    <Float64 name="tau_m" valueReference="29" description="Motor time constant; 0 = ideal motor (QuadSim uses 0.076 s)" causality="parameter" variability="fixed" declaredType="Time" min="0.0" start="0.0"/>
    <Float64 name="J_r" valueReference="30" description="Rotor moment of inertia about its spin axis (gyroscopic torque); 0 = none" causality="parameter" variability="fixed" declaredType="MomentOfInertia" min="0.0" start="0.0"/>
    <Float64 name="x0" valueReference="31" description="Initial position" causality="parameter" variability="fixed" declaredType="Length" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v0" valueReference="32" description="Initial velocity" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="rpy0" valueReference="33" description="Initial roll, pitch, yaw" causality="parameter" variability="fixed" declaredType="Angle.deg" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Omega0" valueReference="34" description="Initial body angular velocity" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dt" valueReference="35" description="Internal integration step (RK4)" causality="parameter" variability="fixed" declaredType="Time" start="0.001"/>
    <Boolean name="wind_enable" valueReference="36" description="Enables the wind (mean plus Dryden turbulence) and its drag force" causality="parameter" variability="fixed" start="false"/>
    <Int32 name="wind_spec" valueReference="37" description="Dryden scale lengths: 0 MIL-F-8785C, 1 MIL-HDBK-1797" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="W20" valueReference="38" description="Wind speed at 20 ft, sets the turbulence intensity (light 15 kn, moderate 30, severe 45)" causality="parameter" variability="fixed" declaredType="Velocity.kn" min="0.0" start="0.0"/>
    <Float64 name="altitude" valueReference="39" description="Altitude for the low-altitude Dryden scales and intensities (up to 1000 ft)" causality="parameter" variability="fixed" declaredType="Length.ft" min="0.0" max="304.8" start="3.048"/>
    <Float64 name="wind_mean" valueReference="40" description="Mean wind, inertial frame" causality="parameter" variability="fixed" declaredType="Velocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="V_min" valueReference="41" description="Lowest airspeed |v - wind_mean| used by the turbulence filters" causality="parameter" variability="fixed" declaredType="Velocity" start="1.0"/>
    <Float64 name="chi" valueReference="42" description="Wind drag coefficients, body axes (thesis eq. 5.6)" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0061 0.0061 0.025">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="wind_gain" valueReference="43" description="Gain on the wind drag force (the thesis&apos; SR test used 10)" causality="parameter" variability="tunable" min="0.0" start="1.0"/>
    <Float64 name="torque_dist" valueReference="44" description="Constant disturbance torque, body frame" causality="parameter" variability="tunable" declaredType="Torque" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="noise_x" valueReference="45" description="Position noise amplitude (uniform in [-a, a])" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="noise_v" valueReference="46" description="Velocity noise amplitude" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="noise_rpy" valueReference="47" description="Roll, pitch, yaw noise amplitude; R_meas is rebuilt from the noisy angles" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="noise_Omega" valueReference="48" description="Body-rate noise amplitude" causality="parameter" variability="fixed" declaredType="AngularVelocity.deg/s" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sensor_period" valueReference="49" description="Sensor sample-and-hold period; 0 samples after every internal step" causality="parameter" variability="fixed" declaredType="Time" min="0.0" start="0.02"/>
    <Int32 name="seed" valueReference="50" description="Seed of the wind and sensor random streams; set between steps, both streams start again from it" causality="parameter" variability="tunable" start="1"/>
    <Float64 name="force_body" valueReference="51" description="Every force on the body but gravity (rotors, aerodynamics, drag, force_ext), body frame" causality="output" variability="continuous" declaredType="Force">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="moment_body" valueReference="52" description="Every moment on the body about its centre of mass (rotors, aerodynamics, gyroscopic, torque_dist, torque_ext), body frame" causality="output" variability="continuous" declaredType="Torque">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="drag_body" valueReference="53" description="Parasitic drag per body axis, -|Vrel| diag(drag_body) Vrel at the centre of mass (RotorPy c_Dx, c_Dy, c_Dz); adds to chi&apos;s drag when the wind is on; 0 = none" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="rotor_drag_xy" valueReference="54" description="In-plane rotor drag (H force) -w k_d v_hub at each hub (RotorPy k_d); 0 = none" causality="parameter" variability="fixed" declaredType="kg/rad" min="0.0" start="0.0"/>
    <Float64 name="rotor_drag_z" valueReference="55" description="Axial rotor drag (induced inflow) -w k_z v_hub,z at each hub (RotorPy k_z); 0 = none" causality="parameter" variability="fixed" declaredType="kg/rad" min="0.0" start="0.0"/>
    <Float64 name="translational_lift" valueReference="56" description="Translational lift, thrust + k_h (v_hub,x^2 + v_hub,y^2) per rotor (RotorPy k_h); 0 = none" causality="parameter" variability="fixed" declaredType="N.s2/m2" min="0.0" start="0.0"/>
    <Float64 name="flap_moment" valueReference="57" description="Blade-flapping moment k_flap w (v_hub x e3) per rotor, body z down (RotorPy k_flap, whose z is up: -k_flap w (v_hub x e3_up)); 0 = none" causality="parameter" variability="fixed" declaredType="kg.m/rad" start="0.0"/>
    <Boolean name="ground_effect" valueReference="58" description="Ground effect (Cheeseman-Bennett): each rotor&apos;s thrust times 1/(1 - (rotor_radius/(4h))^2), h the hub&apos;s height above the plane z = ground_z, clamped at h &gt;= rotor_radius/2" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="ground_z" valueReference="59" description="Inertial z of the ground plane (z down: the vehicle flies at z &lt; ground_z)" causality="parameter" variability="fixed" declaredType="Length" start="0.0"/>
    <Float64 name="rotor_radius" valueReference="60" description="Rotor radius, for the ground effect" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="0.1"/>
    <Boolean name="aero_hold" valueReference="61" description="Work the aerodynamics (rotor drag, translational lift, flapping, drag_body, ground effect) out once per internal step, at its start, and hold them over the RK4 stages as the wind is held: cheaper, first order in that wrench; false = at every stage" causality="parameter" variability="fixed" start="false"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies="1"/>
    <Output valueReference="11" dependencies="1"/>
    <Output valueReference="12" dependencies="1"/>
    <Output valueReference="13" dependencies=""/>
    <Output valueReference="14" dependencies=""/>
    <Output valueReference="15" dependencies=""/>
    <Output valueReference="16" dependencies=""/>
    <Output valueReference="17" dependencies=""/>
    <Output valueReference="18" dependencies=""/>
    <Output valueReference="19" dependencies=""/>
    <Output valueReference="51" dependencies="1 2"/>
    <Output valueReference="52" dependencies="1 3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="12"/>
    <InitialUnknown valueReference="13"/>
    <InitialUnknown valueReference="14"/>
    <InitialUnknown valueReference="15"/>
    <InitialUnknown valueReference="16"/>
    <InitialUnknown valueReference="17"/>
    <InitialUnknown valueReference="18"/>
    <InitialUnknown valueReference="19"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
  </ModelStructure>
</fmiModelDescription>
