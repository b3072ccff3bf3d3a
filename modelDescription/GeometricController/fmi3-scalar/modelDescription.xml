<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="GeometricController" instantiationToken="{5b0d8f52-6a3c-4e1f-9d27-3c8a4e7b1f60}" description="Geometric tracking controller on SE(3) (Lee, Leok, McClamroch 2010) in the thesis&apos; normalised form, sampled with zero-order hold; outputs rotor speed commands" author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="GeometricController" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false"/>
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
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232" offset="0.0"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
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
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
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
    <Float64Type name="AngularAcceleration" quantity="AngularAcceleration" unit="rad/s2"/>
    <Float64Type name="AngularVelocity" quantity="AngularVelocity" unit="rad/s"/>
    <Float64Type name="1/s" unit="1/s"/>
    <Float64Type name="Angle" quantity="Angle" unit="rad"/>
    <Float64Type name="Velocity" quantity="Velocity" unit="m/s"/>
    <Float64Type name="Angle.deg" quantity="Angle" unit="rad" displayUnit="deg"/>
    <Float64Type name="Jerk" quantity="Jerk" unit="m/s3"/>
    <Float64Type name="Snap" quantity="Snap" unit="m/s4"/>
    <Float64Type name="1/s2" unit="1/s2"/>
    <Float64Type name="Force" quantity="Force" unit="N"/>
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
    <Float64 name="kx[1]" valueReference="1000021" description="position gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="12.6"/>
    <Float64 name="kx[2]" valueReference="1000022" description="position gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="12.6"/>
    <Float64 name="kx[3]" valueReference="1000023" description="position gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="12.6"/>
    <Float64 name="kv[1]" valueReference="1000024" description="velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6"/>
    <Float64 name="kv[2]" valueReference="1000025" description="velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6"/>
    <Float64 name="kv[3]" valueReference="1000026" description="velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6"/>
    <Float64 name="kR[1]" valueReference="1000027" description="attitude gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="9.2"/>
    <Float64 name="kR[2]" valueReference="1000028" description="attitude gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="9.2"/>
    <Float64 name="kR[3]" valueReference="1000029" description="attitude gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="9.2"/>
    <Float64 name="kOmega[1]" valueReference="1000030" description="angular-velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6"/>
    <Float64 name="kOmega[2]" valueReference="1000031" description="angular-velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6"/>
    <Float64 name="kOmega[3]" valueReference="1000032" description="angular-velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6"/>
    <Int32 name="gain_convention" valueReference="1000033" description="0 = normalised (thesis: position gains times m, attitude gains times J, 1/s2 and 1/s); 1 = Lee 2010 units (N/m, N.s/m, N.m/rad, N.m.s/rad)" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Int32 name="moment_law" valueReference="1000034" description="0 = Lee 2010 eq. 16; 1 = feed-forward in the desired rate (R^T Rc Omegac)^ J (R^T Rc Omegac) + J R^T Rc dOmegac" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <String name="desired_rates" valueReference="1000035" description="&apos;analytic&apos; (from jerk, snap and the heading&apos;s derivatives), &apos;finite_difference&apos; (Rc through a critically damped filter on SO(3) of bandwidth rate_bandwidth; its rate and acceleration) or &apos;raw_difference&apos; (the thesis&apos; backward differences of Rc across samples)" causality="parameter" variability="fixed">
      <Start value="analytic"/>
    </String>
    <Float64 name="dOmega_max" valueReference="1000036" description="clip of each component of the differenced dOmegac (raw_difference only)" causality="parameter" variability="fixed" declaredType="AngularAcceleration" min="0.0" start="50.0"/>
    <Float64 name="rate_bandwidth" valueReference="1000037" description="natural frequency of the attitude command filter (finite_difference only), at most 1/sample_period" causality="parameter" variability="fixed" declaredType="AngularVelocity" min="0.0" start="10.0"/>
    <Int32 name="thrust_law" valueReference="1000038" description="0 = projection f = A . R e3; 1 = thesis eq. 3.51, f = cos(alpha) A . R e3" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="kIx[1]" valueReference="1000039" description="augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <Float64 name="kIx[2]" valueReference="1000040" description="augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <Float64 name="kIx[3]" valueReference="1000041" description="augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <Float64 name="c1" valueReference="1000042" description="weight of ex in the position integrand" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="2.0"/>
    <Float64 name="sigma_x" valueReference="1000043" description="bound of each component of the position integral" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="1.0"/>
    <Float64 name="kIR[1]" valueReference="1000044" description="augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <Float64 name="kIR[2]" valueReference="1000045" description="augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <Float64 name="kIR[3]" valueReference="1000046" description="augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0"/>
    <Float64 name="c2" valueReference="1000047" description="weight of eR in the attitude integrand" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="2.0"/>
    <Float64 name="sigma_R" valueReference="1000048" description="bound of each component of the attitude integral" causality="parameter" variability="fixed" declaredType="Angle" min="0.0" start="0.5"/>
    <Boolean name="recovery_shaping" valueReference="1000049" description="augmentation, off by default: far from the reference, bound the velocity command and the horizontal acceleration demand smoothly (tanh beyond shaping_knee of each bound) and steepen the attitude error beyond shaping_knee_psi" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="max_speed_horizontal" valueReference="1000050" description="recovery shaping: bound of the horizontal speed the position error asks for" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="3.0"/>
    <Float64 name="max_speed_vertical" valueReference="1000051" description="recovery shaping: bound of the vertical speed the position error asks for" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="3.0"/>
    <Float64 name="max_accel_horizontal" valueReference="1000052" description="recovery shaping: bound of the horizontal acceleration the position loop asks for" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="12.0"/>
    <Float64 name="shaping_knee" valueReference="1000053" description="recovery shaping: fraction of each bound up to which the demand is unchanged, in (0, 1)" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.7"/>
    <Float64 name="shaping_knee_psi" valueReference="1000054" description="recovery shaping: attitude error function Psi beyond which eR is steepened, in (0, 2)" causality="parameter" variability="fixed" min="0.0" max="2.0" start="0.7"/>
    <Boolean name="thrust_limits" valueReference="1000055" description="augmentation, off by default: bound the thrust vector (vertical part between min_thrust_fraction of the weight and the rotors&apos; total thrust, tilt at most max_tilt, length at most the rotors&apos; total thrust) and predict the acceleration in the analytic rates from the thrust the rotors can give" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="max_tilt" valueReference="1000056" description="thrust limits: largest angle between the thrust direction and the vertical, in (0, pi/2)" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" max="1.5707963267948966" start="1.0471975511965979"/>
    <Float64 name="min_thrust_fraction" valueReference="1000057" description="thrust limits: least vertical part of the thrust vector, as a fraction of the weight m g" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="x[1]" valueReference="1000058" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="x[2]" valueReference="1000059" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="x[3]" valueReference="1000060" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="v[1]" valueReference="1000061" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="v[2]" valueReference="1000062" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="v[3]" valueReference="1000063" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="R[1,1]" valueReference="1000064" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="R[1,2]" valueReference="1000065" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[1,3]" valueReference="1000066" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[2,1]" valueReference="1000067" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[2,2]" valueReference="1000068" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="R[2,3]" valueReference="1000069" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[3,1]" valueReference="1000070" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[3,2]" valueReference="1000071" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="R[3,3]" valueReference="1000072" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="Omega[1]" valueReference="1000073" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="Omega[2]" valueReference="1000074" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="Omega[3]" valueReference="1000075" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0"/>
    <Float64 name="xd[1]" valueReference="1000076" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="xd[2]" valueReference="1000077" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="xd[3]" valueReference="1000078" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0"/>
    <Float64 name="vd[1]" valueReference="1000079" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="vd[2]" valueReference="1000080" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="vd[3]" valueReference="1000081" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0"/>
    <Float64 name="ad[1]" valueReference="1000082" description="desired acceleration" causality="input" variability="continuous" declaredType="Acceleration" start="0.0"/>
    <Float64 name="ad[2]" valueReference="1000083" description="desired acceleration" causality="input" variability="continuous" declaredType="Acceleration" start="0.0"/>
    <Float64 name="ad[3]" valueReference="1000084" description="desired acceleration" causality="input" variability="continuous" declaredType="Acceleration" start="0.0"/>
    <Float64 name="jd[1]" valueReference="1000085" description="desired jerk" causality="input" variability="continuous" declaredType="Jerk" start="0.0"/>
    <Float64 name="jd[2]" valueReference="1000086" description="desired jerk" causality="input" variability="continuous" declaredType="Jerk" start="0.0"/>
    <Float64 name="jd[3]" valueReference="1000087" description="desired jerk" causality="input" variability="continuous" declaredType="Jerk" start="0.0"/>
    <Float64 name="sd[1]" valueReference="1000088" description="desired snap" causality="input" variability="continuous" declaredType="Snap" start="0.0"/>
    <Float64 name="sd[2]" valueReference="1000089" description="desired snap" causality="input" variability="continuous" declaredType="Snap" start="0.0"/>
    <Float64 name="sd[3]" valueReference="1000090" description="desired snap" causality="input" variability="continuous" declaredType="Snap" start="0.0"/>
    <Float64 name="b1d[1]" valueReference="1000091" description="desired heading direction" causality="input" variability="continuous" start="1.0"/>
    <Float64 name="b1d[2]" valueReference="1000092" description="desired heading direction" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="b1d[3]" valueReference="1000093" description="desired heading direction" causality="input" variability="continuous" start="0.0"/>
    <Float64 name="db1d[1]" valueReference="1000094" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="-0.0"/>
    <Float64 name="db1d[2]" valueReference="1000095" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="0.0"/>
    <Float64 name="db1d[3]" valueReference="1000096" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="0.0"/>
    <Float64 name="d2b1d[1]" valueReference="1000097" description="second derivative of b1d" causality="input" variability="continuous" declaredType="1/s2" start="-0.0"/>
    <Float64 name="d2b1d[2]" valueReference="1000098" description="second derivative of b1d" causality="input" variability="continuous" declaredType="1/s2" start="0.0"/>
    <Float64 name="d2b1d[3]" valueReference="1000099" description="second derivative of b1d" causality="input" variability="continuous" declaredType="1/s2" start="0.0"/>
    <Float64 name="yawd" valueReference="1000100" description="desired yaw (not used: the heading comes from b1d)" causality="input" variability="continuous" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="rotor_speed_cmd[1]" valueReference="1000101" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed_cmd[2]" valueReference="1000102" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed_cmd[3]" valueReference="1000103" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="rotor_speed_cmd[4]" valueReference="1000104" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm"/>
    <Float64 name="f" valueReference="1000105" description="commanded thrust, before rotor limits" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M[1]" valueReference="1000106" description="commanded body torque, before rotor limits" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M[2]" valueReference="1000107" description="commanded body torque, before rotor limits" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M[3]" valueReference="1000108" description="commanded body torque, before rotor limits" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="f_alloc" valueReference="1000109" description="thrust the rotor commands produce (f unless saturated)" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M_alloc[1]" valueReference="1000110" description="body torque the rotor commands produce (M unless saturated)" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M_alloc[2]" valueReference="1000111" description="body torque the rotor commands produce (M unless saturated)" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="M_alloc[3]" valueReference="1000112" description="body torque the rotor commands produce (M unless saturated)" causality="output" variability="continuous" declaredType="Torque"/>
    <Float64 name="Rc[1,1]" valueReference="1000113" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[1,2]" valueReference="1000114" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[1,3]" valueReference="1000115" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[2,1]" valueReference="1000116" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[2,2]" valueReference="1000117" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[2,3]" valueReference="1000118" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[3,1]" valueReference="1000119" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[3,2]" valueReference="1000120" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Rc[3,3]" valueReference="1000121" description="commanded attitude, row-major" causality="output" variability="continuous"/>
    <Float64 name="Omegac[1]" valueReference="1000122" description="commanded angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="Omegac[2]" valueReference="1000123" description="commanded angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="Omegac[3]" valueReference="1000124" description="commanded angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="dOmegac[1]" valueReference="1000125" description="commanded angular acceleration" causality="output" variability="continuous" declaredType="AngularAcceleration"/>
    <Float64 name="dOmegac[2]" valueReference="1000126" description="commanded angular acceleration" causality="output" variability="continuous" declaredType="AngularAcceleration"/>
    <Float64 name="dOmegac[3]" valueReference="1000127" description="commanded angular acceleration" causality="output" variability="continuous" declaredType="AngularAcceleration"/>
    <Float64 name="eR[1]" valueReference="1000128" description="attitude error" causality="output" variability="continuous"/>
    <Float64 name="eR[2]" valueReference="1000129" description="attitude error" causality="output" variability="continuous"/>
    <Float64 name="eR[3]" valueReference="1000130" description="attitude error" causality="output" variability="continuous"/>
    <Float64 name="eOmega[1]" valueReference="1000131" description="angular-velocity error" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="eOmega[2]" valueReference="1000132" description="angular-velocity error" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="eOmega[3]" valueReference="1000133" description="angular-velocity error" causality="output" variability="continuous" declaredType="AngularVelocity"/>
    <Float64 name="ex[1]" valueReference="1000134" description="position error x - xd" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="ex[2]" valueReference="1000135" description="position error x - xd" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="ex[3]" valueReference="1000136" description="position error x - xd" causality="output" variability="continuous" declaredType="Length"/>
    <Float64 name="ev[1]" valueReference="1000137" description="velocity error v - vd" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="ev[2]" valueReference="1000138" description="velocity error v - vd" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="ev[3]" valueReference="1000139" description="velocity error v - vd" causality="output" variability="continuous" declaredType="Velocity"/>
    <Float64 name="Psi" valueReference="1000140" description="attitude error function 0.5 tr(I - Rc^T R)" causality="output" variability="continuous"/>
    <Boolean name="saturated" valueReference="1000141" description="the rotor limits did not allow f and M (see allocation)" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1000101" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000102" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000103" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000104" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000105" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000106" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000107" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000108" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000109" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000110" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000111" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000112" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000113" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000114" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000115" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000116" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000117" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000118" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000119" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000120" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000121" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000122" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000123" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000124" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000125" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000126" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000127" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000128" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000129" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000130" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000131" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000132" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000133" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000134" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000135" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000136" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000137" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000138" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000139" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000140" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <Output valueReference="1000141" dependencies="1000058 1000059 1000060 1000061 1000062 1000063 1000064 1000065 1000066 1000067 1000068 1000069 1000070 1000071 1000072 1000073 1000074 1000075 1000076 1000077 1000078 1000079 1000080 1000081 1000082 1000083 1000084 1000085 1000086 1000087 1000088 1000089 1000090 1000091 1000092 1000093 1000094 1000095 1000096 1000097 1000098 1000099"/>
    <InitialUnknown valueReference="1000101"/>
    <InitialUnknown valueReference="1000102"/>
    <InitialUnknown valueReference="1000103"/>
    <InitialUnknown valueReference="1000104"/>
    <InitialUnknown valueReference="1000105"/>
    <InitialUnknown valueReference="1000106"/>
    <InitialUnknown valueReference="1000107"/>
    <InitialUnknown valueReference="1000108"/>
    <InitialUnknown valueReference="1000109"/>
    <InitialUnknown valueReference="1000110"/>
    <InitialUnknown valueReference="1000111"/>
    <InitialUnknown valueReference="1000112"/>
    <InitialUnknown valueReference="1000113"/>
    <InitialUnknown valueReference="1000114"/>
    <InitialUnknown valueReference="1000115"/>
    <InitialUnknown valueReference="1000116"/>
    <InitialUnknown valueReference="1000117"/>
    <InitialUnknown valueReference="1000118"/>
    <InitialUnknown valueReference="1000119"/>
    <InitialUnknown valueReference="1000120"/>
    <InitialUnknown valueReference="1000121"/>
    <InitialUnknown valueReference="1000122"/>
    <InitialUnknown valueReference="1000123"/>
    <InitialUnknown valueReference="1000124"/>
    <InitialUnknown valueReference="1000125"/>
    <InitialUnknown valueReference="1000126"/>
    <InitialUnknown valueReference="1000127"/>
    <InitialUnknown valueReference="1000128"/>
    <InitialUnknown valueReference="1000129"/>
    <InitialUnknown valueReference="1000130"/>
    <InitialUnknown valueReference="1000131"/>
    <InitialUnknown valueReference="1000132"/>
    <InitialUnknown valueReference="1000133"/>
    <InitialUnknown valueReference="1000134"/>
    <InitialUnknown valueReference="1000135"/>
    <InitialUnknown valueReference="1000136"/>
    <InitialUnknown valueReference="1000137"/>
    <InitialUnknown valueReference="1000138"/>
    <InitialUnknown valueReference="1000139"/>
    <InitialUnknown valueReference="1000140"/>
    <InitialUnknown valueReference="1000141"/>
  </ModelStructure>
</fmiModelDescription>
