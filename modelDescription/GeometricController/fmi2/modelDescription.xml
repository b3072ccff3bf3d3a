<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="GeometricController" guid="{5b0d8f52-6a3c-4e1f-9d27-3c8a4e7b1f60}" description="Geometric tracking controller on SE(3) (Lee, Leok, McClamroch 2010) in the thesis&apos; normalised form, sampled with zero-order hold; outputs rotor speed commands" author="The quadrotor FMU authors" version="0.1.0" copyright="Copyright (c) The quadrotor FMU authors" license="MIT OR Apache-2.0" generationTool="quadfmi-fmi-export" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="GeometricController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <SimpleType name="AngularAcceleration">
      <Real quantity="AngularAcceleration" unit="rad/s2"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
    <SimpleType name="1/s">
      <Real unit="1/s"/>
    </SimpleType>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad"/>
    </SimpleType>
    <SimpleType name="Velocity">
      <Real quantity="Velocity" unit="m/s"/>
    </SimpleType>
    <SimpleType name="Angle.deg">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Jerk">
      <Real quantity="Jerk" unit="m/s3"/>
    </SimpleType>
    <SimpleType name="Snap">
      <Real quantity="Snap" unit="m/s4"/>
    </SimpleType>
    <SimpleType name="1/s2">
      <Real unit="1/s2"/>
    </SimpleType>
    <SimpleType name="Force">
      <Real quantity="Force" unit="N"/>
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
    <ScalarVariable name="kx[1]" valueReference="21" description="position gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="12.6"/>
    </ScalarVariable>
    <ScalarVariable name="kx[2]" valueReference="22" description="position gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="12.6"/>
    </ScalarVariable>
    <ScalarVariable name="kx[3]" valueReference="23" description="position gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="12.6"/>
    </ScalarVariable>
    <ScalarVariable name="kv[1]" valueReference="24" description="velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="5.6"/>
    </ScalarVariable>
    <ScalarVariable name="kv[2]" valueReference="25" description="velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="5.6"/>
    </ScalarVariable>
    <ScalarVariable name="kv[3]" valueReference="26" description="velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="5.6"/>
    </ScalarVariable>
    <ScalarVariable name="kR[1]" valueReference="27" description="attitude gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="9.2"/>
    </ScalarVariable>
    <ScalarVariable name="kR[2]" valueReference="28" description="attitude gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="9.2"/>
    </ScalarVariable>
    <ScalarVariable name="kR[3]" valueReference="29" description="attitude gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="9.2"/>
    </ScalarVariable>
    <ScalarVariable name="kOmega[1]" valueReference="30" description="angular-velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="5.6"/>
    </ScalarVariable>
    <ScalarVariable name="kOmega[2]" valueReference="31" description="angular-velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="5.6"/>
    </ScalarVariable>
    <ScalarVariable name="kOmega[3]" valueReference="32" description="angular-velocity gain per axis (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="5.6"/>
    </ScalarVariable>
    <ScalarVariable name="gain_convention" valueReference="33" description="0 = normalised (thesis: position gains times m, attitude gains times J, 1/s2 and 1/s); 1 = Lee 2010 units (N/m, N.s/m, N.m/rad, N.m.s/rad)" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="moment_law" valueReference="34" description="0 = Lee 2010 eq. 16; 1 = feed-forward in the desired rate (R^T Rc Omegac)^ J (R^T Rc Omegac) + J R^T Rc dOmegac" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="desired_rates" valueReference="35" description="&apos;analytic&apos; (from jerk, snap and the heading&apos;s derivatives), &apos;finite_difference&apos; (Rc through a critically damped filter on SO(3) of bandwidth rate_bandwidth; its rate and acceleration) or &apos;raw_difference&apos; (the thesis&apos; backward differences of Rc across samples)" causality="parameter" variability="fixed">
      <String start="analytic"/>
    </ScalarVariable>
    <ScalarVariable name="dOmega_max" valueReference="36" description="clip of each component of the differenced dOmegac (raw_difference only)" causality="parameter" variability="fixed">
      <Real declaredType="AngularAcceleration" unit="rad/s2" min="0.0" start="50.0"/>
    </ScalarVariable>
    <ScalarVariable name="rate_bandwidth" valueReference="37" description="natural frequency of the attitude command filter (finite_difference only), at most 1/sample_period" causality="parameter" variability="fixed">
      <Real declaredType="AngularVelocity" unit="rad/s" min="0.0" start="10.0"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_law" valueReference="38" description="0 = projection f = A . R e3; 1 = thesis eq. 3.51, f = cos(alpha) A . R e3" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="kIx[1]" valueReference="39" description="augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="kIx[2]" valueReference="40" description="augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="kIx[3]" valueReference="41" description="augmentation, off at 0: position integral gain per axis, on eIx = int(c1 ex + ev) (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="c1" valueReference="42" description="weight of ex in the position integrand" causality="parameter" variability="fixed">
      <Real declaredType="1/s" unit="1/s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_x" valueReference="43" description="bound of each component of the position integral" causality="parameter" variability="fixed">
      <Real declaredType="Length" unit="m" min="0.0" start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="kIR[1]" valueReference="44" description="augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="kIR[2]" valueReference="45" description="augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="kIR[3]" valueReference="46" description="augmentation, off at 0: attitude integral gain per axis, on eIR = int(eOmega + c2 eR) (units per gain_convention)" causality="parameter" variability="fixed">
      <Real min="0.0" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="c2" valueReference="47" description="weight of eR in the attitude integrand" causality="parameter" variability="fixed">
      <Real declaredType="1/s" unit="1/s" min="0.0" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="sigma_R" valueReference="48" description="bound of each component of the attitude integral" causality="parameter" variability="fixed">
      <Real declaredType="Angle" unit="rad" min="0.0" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="recovery_shaping" valueReference="49" description="augmentation, off by default: far from the reference, bound the velocity command and the horizontal acceleration demand smoothly (tanh beyond shaping_knee of each bound) and steepen the attitude error beyond shaping_knee_psi" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="max_speed_horizontal" valueReference="50" description="recovery shaping: bound of the horizontal speed the position error asks for" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_speed_vertical" valueReference="51" description="recovery shaping: bound of the vertical speed the position error asks for" causality="parameter" variability="fixed">
      <Real declaredType="Velocity" unit="m/s" min="0.0" start="3.0"/>
    </ScalarVariable>
    <ScalarVariable name="max_accel_horizontal" valueReference="52" description="recovery shaping: bound of the horizontal acceleration the position loop asks for" causality="parameter" variability="fixed">
      <Real declaredType="Acceleration" unit="m/s2" min="0.0" start="12.0"/>
    </ScalarVariable>
    <ScalarVariable name="shaping_knee" valueReference="53" description="recovery shaping: fraction of each bound up to which the demand is unchanged, in (0, 1)" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="shaping_knee_psi" valueReference="54" description="recovery shaping: attitude error function Psi beyond which eR is steepened, in (0, 2)" causality="parameter" variability="fixed">
      <Real min="0.0" max="2.0" start="0.7"/>
    </ScalarVariable>
    <ScalarVariable name="thrust_limits" valueReference="55" description="augmentation, off by default: bound the thrust vector (vertical part between min_thrust_fraction of the weight and the rotors&apos; total thrust, tilt at most max_tilt, length at most the rotors&apos; total thrust) and predict the acceleration in the analytic rates from the thrust the rotors can give" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="max_tilt" valueReference="56" description="thrust limits: largest angle between the thrust direction and the vertical, in (0, pi/2)" causality="parameter" variability="fixed">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" min="0.0" max="1.5707963267948966" start="1.0471975511965979"/>
    </ScalarVariable>
    <ScalarVariable name="min_thrust_fraction" valueReference="57" description="thrust limits: least vertical part of the thrust vector, as a fraction of the weight m g" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="x[1]" valueReference="58" description="measured position, inertial, z down" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[2]" valueReference="59" description="measured position, inertial, z down" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="x[3]" valueReference="60" description="measured position, inertial, z down" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[1]" valueReference="61" description="measured inertial velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[2]" valueReference="62" description="measured inertial velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="v[3]" valueReference="63" description="measured inertial velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,1]" valueReference="64" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,2]" valueReference="65" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[1,3]" valueReference="66" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,1]" valueReference="67" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,2]" valueReference="68" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[2,3]" valueReference="69" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,1]" valueReference="70" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,2]" valueReference="71" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="R[3,3]" valueReference="72" description="measured attitude, body to inertial, row-major" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[1]" valueReference="73" description="measured body angular velocity" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[2]" valueReference="74" description="measured body angular velocity" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Omega[3]" valueReference="75" description="measured body angular velocity" causality="input" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xd[1]" valueReference="76" description="desired position" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xd[2]" valueReference="77" description="desired position" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="xd[3]" valueReference="78" description="desired position" causality="input" variability="continuous">
      <Real declaredType="Length" unit="m" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vd[1]" valueReference="79" description="desired velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vd[2]" valueReference="80" description="desired velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="vd[3]" valueReference="81" description="desired velocity" causality="input" variability="continuous">
      <Real declaredType="Velocity" unit="m/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ad[1]" valueReference="82" description="desired acceleration" causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ad[2]" valueReference="83" description="desired acceleration" causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="ad[3]" valueReference="84" description="desired acceleration" causality="input" variability="continuous">
      <Real declaredType="Acceleration" unit="m/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jd[1]" valueReference="85" description="desired jerk" causality="input" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jd[2]" valueReference="86" description="desired jerk" causality="input" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="jd[3]" valueReference="87" description="desired jerk" causality="input" variability="continuous">
      <Real declaredType="Jerk" unit="m/s3" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sd[1]" valueReference="88" description="desired snap" causality="input" variability="continuous">
      <Real declaredType="Snap" unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sd[2]" valueReference="89" description="desired snap" causality="input" variability="continuous">
      <Real declaredType="Snap" unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="sd[3]" valueReference="90" description="desired snap" causality="input" variability="continuous">
      <Real declaredType="Snap" unit="m/s4" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b1d[1]" valueReference="91" description="desired heading direction" causality="input" variability="continuous">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="b1d[2]" valueReference="92" description="desired heading direction" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="b1d[3]" valueReference="93" description="desired heading direction" causality="input" variability="continuous">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[1]" valueReference="94" description="derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s" unit="1/s" start="-0.0"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[2]" valueReference="95" description="derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s" unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="db1d[3]" valueReference="96" description="derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s" unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[1]" valueReference="97" description="second derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2" start="-0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[2]" valueReference="98" description="second derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="d2b1d[3]" valueReference="99" description="second derivative of b1d" causality="input" variability="continuous">
      <Real declaredType="1/s2" unit="1/s2" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="yawd" valueReference="100" description="desired yaw (not used: the heading comes from b1d)" causality="input" variability="continuous">
      <Real declaredType="Angle.deg" unit="rad" displayUnit="deg" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[1]" valueReference="101" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[2]" valueReference="102" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[3]" valueReference="103" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="rotor_speed_cmd[4]" valueReference="104" description="commanded rotor speeds" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity.rpm" unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <ScalarVariable name="f" valueReference="105" description="commanded thrust, before rotor limits" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M[1]" valueReference="106" description="commanded body torque, before rotor limits" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[2]" valueReference="107" description="commanded body torque, before rotor limits" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M[3]" valueReference="108" description="commanded body torque, before rotor limits" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="f_alloc" valueReference="109" description="thrust the rotor commands produce (f unless saturated)" causality="output" variability="continuous">
      <Real declaredType="Force" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="M_alloc[1]" valueReference="110" description="body torque the rotor commands produce (M unless saturated)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_alloc[2]" valueReference="111" description="body torque the rotor commands produce (M unless saturated)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="M_alloc[3]" valueReference="112" description="body torque the rotor commands produce (M unless saturated)" causality="output" variability="continuous">
      <Real declaredType="Torque" unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="Rc[1,1]" valueReference="113" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[1,2]" valueReference="114" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[1,3]" valueReference="115" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[2,1]" valueReference="116" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[2,2]" valueReference="117" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[2,3]" valueReference="118" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[3,1]" valueReference="119" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[3,2]" valueReference="120" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Rc[3,3]" valueReference="121" description="commanded attitude, row-major" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="Omegac[1]" valueReference="122" description="commanded angular velocity" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omegac[2]" valueReference="123" description="commanded angular velocity" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="Omegac[3]" valueReference="124" description="commanded angular velocity" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="dOmegac[1]" valueReference="125" description="commanded angular acceleration" causality="output" variability="continuous">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dOmegac[2]" valueReference="126" description="commanded angular acceleration" causality="output" variability="continuous">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="dOmegac[3]" valueReference="127" description="commanded angular acceleration" causality="output" variability="continuous">
      <Real declaredType="AngularAcceleration" unit="rad/s2"/>
    </ScalarVariable>
    <ScalarVariable name="eR[1]" valueReference="128" description="attitude error" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eR[2]" valueReference="129" description="attitude error" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eR[3]" valueReference="130" description="attitude error" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="eOmega[1]" valueReference="131" description="angular-velocity error" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="eOmega[2]" valueReference="132" description="angular-velocity error" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="eOmega[3]" valueReference="133" description="angular-velocity error" causality="output" variability="continuous">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="ex[1]" valueReference="134" description="position error x - xd" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ex[2]" valueReference="135" description="position error x - xd" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ex[3]" valueReference="136" description="position error x - xd" causality="output" variability="continuous">
      <Real declaredType="Length" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="ev[1]" valueReference="137" description="velocity error v - vd" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ev[2]" valueReference="138" description="velocity error v - vd" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="ev[3]" valueReference="139" description="velocity error v - vd" causality="output" variability="continuous">
      <Real declaredType="Velocity" unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="Psi" valueReference="140" description="attitude error function 0.5 tr(I - Rc^T R)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <ScalarVariable name="saturated" valueReference="141" description="the rotor limits did not allow f and M (see allocation)" causality="output" variability="discrete">
      <Boolean/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="102" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="103" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="104" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="105" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="106" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="107" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="108" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="109" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="110" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="111" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="112" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="113" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="114" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="115" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="116" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="117" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="118" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="119" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="120" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="121" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="122" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="123" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="124" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="125" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="126" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="127" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="128" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="129" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="130" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="131" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="132" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="133" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="134" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="135" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="136" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="137" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="138" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="139" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="140" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="141" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
      <Unknown index="142" dependencies="59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="102"/>
      <Unknown index="103"/>
      <Unknown index="104"/>
      <Unknown index="105"/>
      <Unknown index="106"/>
      <Unknown index="107"/>
      <Unknown index="108"/>
      <Unknown index="109"/>
      <Unknown index="110"/>
      <Unknown index="111"/>
      <Unknown index="112"/>
      <Unknown index="113"/>
      <Unknown index="114"/>
      <Unknown index="115"/>
      <Unknown index="116"/>
      <Unknown index="117"/>
      <Unknown index="118"/>
      <Unknown index="119"/>
      <Unknown index="120"/>
      <Unknown index="121"/>
      <Unknown index="122"/>
      <Unknown index="123"/>
      <Unknown index="124"/>
      <Unknown index="125"/>
      <Unknown index="126"/>
      <Unknown index="127"/>
      <Unknown index="128"/>
      <Unknown index="129"/>
      <Unknown index="130"/>
      <Unknown index="131"/>
      <Unknown index="132"/>
      <Unknown index="133"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
