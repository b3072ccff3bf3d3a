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
    <Float64 name="kx" valueReference="13" description="position gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="12.6 12.6 12.6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="kv" valueReference="14" description="velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6 5.6 5.6">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="kR" valueReference="15" description="attitude gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="9.2 9.2 9.2">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="kOmega" valueReference="16" description="angular-velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="5.6 5.6 5.6">
      <Dimension start="3"/>
    </Float64>
    <Int32 name="gain_convention" valueReference="17" description="0 = normalised (thesis: position gains times m, attitude gains times J, 1/s2 and 1/s); 1 = Lee 2010 units (N/m, N.s/m, N.m/rad, N.m.s/rad)" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Int32 name="moment_law" valueReference="18" description="0 = Lee 2010 eq. 16; 1 = feed-forward in the desired rate (R^T Rc Omegac)^ J (R^T Rc Omegac) + J R^T Rc dOmegac" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <String name="desired_rates" valueReference="19" description="&apos;analytic&apos; (from jerk, snap and the heading&apos;s derivatives), &apos;finite_difference&apos; (Rc through a critically damped filter on SO(3) of bandwidth rate_bandwidth; its rate and acceleration) or &apos;raw_difference&apos; (the thesis&apos; backward differences of Rc across samples)" causality="parameter" variability="fixed">
      <Start value="analytic"/>
    </String>
    <Float64 name="dOmega_max" valueReference="20" description="clip of each component of the differenced dOmegac (raw_difference only)" causality="parameter" variability="fixed" declaredType="AngularAcceleration" min="0.0" start="50.0"/>
    <Float64 name="rate_bandwidth" valueReference="21" description="natural frequency of the attitude command filter (finite_difference only), at most 1/sample_period" causality="parameter" variability="fixed" declaredType="AngularVelocity" min="0.0" start="10.0"/>
    <Int32 name="thrust_law" valueReference="22" description="0 = projection f = A . R e3; 1 = thesis eq. 3.51, f = cos(alpha) A . R e3" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="kIx" valueReference="23" description="augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="c1" valueReference="24" description="weight of ex in the position integrand" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="2.0"/>
    <Float64 name="sigma_x" valueReference="25" description="bound of each component of the position integral" causality="parameter" variability="fixed" declaredType="Length" min="0.0" start="1.0"/>
    <Float64 name="kIR" valueReference="26" description="augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)" causality="parameter" variability="fixed" min="0.0" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="c2" valueReference="27" description="weight of eR in the attitude integrand" causality="parameter" variability="fixed" declaredType="1/s" min="0.0" start="2.0"/>
    <Float64 name="sigma_R" valueReference="28" description="bound of each component of the attitude integral" causality="parameter" variability="fixed" declaredType="Angle" min="0.0" start="0.5"/>
    <Boolean name="recovery_shaping" valueReference="29" description="augmentation, off by default: far from the reference, bound the velocity command and the horizontal acceleration demand smoothly (tanh beyond shaping_knee of each bound) and steepen the attitude error beyond shaping_knee_psi" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="max_speed_horizontal" valueReference="30" description="recovery shaping: bound of the horizontal speed the position error asks for" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="3.0"/>
    <Float64 name="max_speed_vertical" valueReference="31" description="recovery shaping: bound of the vertical speed the position error asks for" causality="parameter" variability="fixed" declaredType="Velocity" min="0.0" start="3.0"/>
    <Float64 name="max_accel_horizontal" valueReference="32" description="recovery shaping: bound of the horizontal acceleration the position loop asks for" causality="parameter" variability="fixed" declaredType="Acceleration" min="0.0" start="12.0"/>
    <Float64 name="shaping_knee" valueReference="33" description="recovery shaping: fraction of each bound up to which the demand is unchanged, in (0, 1)" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.7"/>
    <Float64 name="shaping_knee_psi" valueReference="34" description="recovery shaping: attitude error function Psi beyond which eR is steepened, in (0, 2)" causality="parameter" variability="fixed" min="0.0" max="2.0" start="0.7"/>
    <Boolean name="thrust_limits" valueReference="35" description="augmentation, off by default: bound the thrust vector (vertical part between min_thrust_fraction of the weight and the rotors&apos; total thrust, tilt at most max_tilt, length at most the rotors&apos; total thrust) and predict the acceleration in the analytic rates from the thrust the rotors can give" causality="parameter" variability="fixed" start="false"/>
    <Float64 name="max_tilt" valueReference="36" description="thrust limits: largest angle between the thrust direction and the vertical, in (0, pi/2)" causality="parameter" variability="fixed" declaredType="Angle.deg" min="0.0" max="1.5707963267948966" start="1.0471975511965979"/>
    <Float64 name="min_thrust_fraction" valueReference="37" description="thrust limits: least vertical part of the thrust vector, as a fraction of the weight m g" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.1"/>
    <Float64 name="x" valueReference="38" description="measured position, inertial, z down" causality="input" variability="continuous" declaredType="Length" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="v" valueReference="39" description="measured inertial velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="R" valueReference="40" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous" start="1.0 0.0 0.0 0.0 1.0 0.0 0.0 0.0 1.0">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Omega" valueReference="41" description="measured body angular velocity" causality="input" variability="continuous" declaredType="AngularVelocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="xd" valueReference="42" description="desired position" causality="input" variability="continuous" declaredType="Length" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="vd" valueReference="43" description="desired velocity" causality="input" variability="continuous" declaredType="Velocity" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ad" valueReference="44" description="desired acceleration" causality="input" variability="continuous" declaredType="Acceleration" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="jd" valueReference="45" description="desired jerk" causality="input" variability="continuous" declaredType="Jerk" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="sd" valueReference="46" description="desired snap" causality="input" variability="continuous" declaredType="Snap" start="0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="b1d" valueReference="47" description="desired heading direction" causality="input" variability="continuous" start="1.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="db1d" valueReference="48" description="derivative of b1d" causality="input" variability="continuous" declaredType="1/s" start="-0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="d2b1d" valueReference="49" description="second derivative of b1d" causality="input" variability="continuous" declaredType="1/s2" start="-0.0 0.0 0.0">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="yawd" valueReference="50" description="desired yaw (not used: the heading comes from b1d)" causality="input" variability="continuous" declaredType="Angle.deg" start="0.0"/>
    <Float64 name="rotor_speed_cmd" valueReference="51" description="commanded rotor speeds" causality="output" variability="continuous" declaredType="AngularVelocity.rpm">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="f" valueReference="52" description="commanded thrust, before rotor limits" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M" valueReference="53" description="commanded body torque, before rotor limits" causality="output" variability="continuous" declaredType="Torque">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="f_alloc" valueReference="54" description="thrust the rotor commands produce (f unless saturated)" causality="output" variability="continuous" declaredType="Force"/>
    <Float64 name="M_alloc" valueReference="55" description="body torque the rotor commands produce (M unless saturated)" causality="output" variability="continuous" declaredType="Torque">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Rc" valueReference="56" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Dimension start="3"/>
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Omegac" valueReference="57" description="commanded angular velocity" causality="output" variability="continuous" declaredType="AngularVelocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="dOmegac" valueReference="58" description="commanded angular acceleration" causality="output" variability="continuous" declaredType="AngularAcceleration">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eR" valueReference="59" description="attitude error" causality="output" variability="continuous">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="eOmega" valueReference="60" description="angular-velocity error" causality="output" variability="continuous" declaredType="AngularVelocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ex" valueReference="61" description="position error x - xd" causality="output" variability="continuous" declaredType="Length">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="ev" valueReference="62" description="velocity error v - vd" causality="output" variability="continuous" declaredType="Velocity">
      <Dimension start="3"/>
    </Float64>
    <Float64 name="Psi" valueReference="63" description="attitude error function 0.5 tr(I - Rc^T R)" causality="output" variability="continuous"/>
    <Boolean name="saturated" valueReference="64" description="the rotor limits did not allow f and M (see allocation)" causality="output" variability="discrete"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="51" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="52" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="53" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="54" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="55" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="56" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="57" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="58" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="59" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="60" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="61" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="62" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="63" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <Output valueReference="64" dependencies="38 39 40 41 42 43 44 45 46 47 48 49"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
    <InitialUnknown valueReference="59"/>
    <InitialUnknown valueReference="60"/>
    <InitialUnknown valueReference="61"/>
    <InitialUnknown valueReference="62"/>
    <InitialUnknown valueReference="63"/>
    <InitialUnknown valueReference="64"/>
  </ModelStructure>
</fmiModelDescription>
