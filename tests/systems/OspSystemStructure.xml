<?xml version="1.0" encoding="UTF-8"?>
<!-- Plant, geometric controller and reference (FMI 2.0) for libcosim: the closed loop of
     closed_loop.toml, element by element. libcosim's fixed-step algorithm with the plant at 1 ms
     and the controller and reference at 20 ms is the master's jacobi algorithm. -->
<OspSystemStructure xmlns="http://opensimulationplatform.com/MSMI/OSPSystemStructure" version="0.1">
    <StartTime>0.0</StartTime>
    <BaseStepSize>0.001</BaseStepSize>
    <Algorithm>fixedStep</Algorithm>
    <Simulators>
        <Simulator name="ctrl" source="../../dist/GeometricController-fmi2.fmu" stepSize="0.02"/>
        <Simulator name="plant" source="../../dist/QuadrotorPlant-fmi2.fmu" stepSize="0.001"/>
        <Simulator name="ref" source="../../dist/Reference-fmi2.fmu" stepSize="0.02">
            <InitialValues>
                <InitialValue variable="trajectory">
                    <String value="smooth"/>
                </InitialValue>
            </InitialValues>
        </Simulator>
    </Simulators>
    <Connections>
        <VariableConnection>
            <Variable simulator="plant" name="x_meas[1]"/>
            <Variable simulator="ctrl" name="x[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="x_meas[2]"/>
            <Variable simulator="ctrl" name="x[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="x_meas[3]"/>
            <Variable simulator="ctrl" name="x[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="v_meas[1]"/>
            <Variable simulator="ctrl" name="v[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="v_meas[2]"/>
            <Variable simulator="ctrl" name="v[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="v_meas[3]"/>
            <Variable simulator="ctrl" name="v[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[1,1]"/>
            <Variable simulator="ctrl" name="R[1,1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[1,2]"/>
            <Variable simulator="ctrl" name="R[1,2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[1,3]"/>
            <Variable simulator="ctrl" name="R[1,3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[2,1]"/>
            <Variable simulator="ctrl" name="R[2,1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[2,2]"/>
            <Variable simulator="ctrl" name="R[2,2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[2,3]"/>
            <Variable simulator="ctrl" name="R[2,3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[3,1]"/>
            <Variable simulator="ctrl" name="R[3,1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[3,2]"/>
            <Variable simulator="ctrl" name="R[3,2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="R_meas[3,3]"/>
            <Variable simulator="ctrl" name="R[3,3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="Omega_meas[1]"/>
            <Variable simulator="ctrl" name="Omega[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="Omega_meas[2]"/>
            <Variable simulator="ctrl" name="Omega[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="plant" name="Omega_meas[3]"/>
            <Variable simulator="ctrl" name="Omega[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="xd[1]"/>
            <Variable simulator="ctrl" name="xd[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="xd[2]"/>
            <Variable simulator="ctrl" name="xd[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="xd[3]"/>
            <Variable simulator="ctrl" name="xd[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="vd[1]"/>
            <Variable simulator="ctrl" name="vd[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="vd[2]"/>
            <Variable simulator="ctrl" name="vd[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="vd[3]"/>
            <Variable simulator="ctrl" name="vd[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="ad[1]"/>
            <Variable simulator="ctrl" name="ad[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="ad[2]"/>
            <Variable simulator="ctrl" name="ad[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="ad[3]"/>
            <Variable simulator="ctrl" name="ad[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="jd[1]"/>
            <Variable simulator="ctrl" name="jd[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="jd[2]"/>
            <Variable simulator="ctrl" name="jd[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="jd[3]"/>
            <Variable simulator="ctrl" name="jd[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="sd[1]"/>
            <Variable simulator="ctrl" name="sd[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="sd[2]"/>
            <Variable simulator="ctrl" name="sd[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="sd[3]"/>
            <Variable simulator="ctrl" name="sd[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="b1d[1]"/>
            <Variable simulator="ctrl" name="b1d[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="b1d[2]"/>
            <Variable simulator="ctrl" name="b1d[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="b1d[3]"/>
            <Variable simulator="ctrl" name="b1d[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="db1d[1]"/>
            <Variable simulator="ctrl" name="db1d[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="db1d[2]"/>
            <Variable simulator="ctrl" name="db1d[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="db1d[3]"/>
            <Variable simulator="ctrl" name="db1d[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="d2b1d[1]"/>
            <Variable simulator="ctrl" name="d2b1d[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="d2b1d[2]"/>
            <Variable simulator="ctrl" name="d2b1d[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="d2b1d[3]"/>
            <Variable simulator="ctrl" name="d2b1d[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ref" name="yawd"/>
            <Variable simulator="ctrl" name="yawd"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ctrl" name="rotor_speed_cmd[1]"/>
            <Variable simulator="plant" name="rotor_speed_cmd[1]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ctrl" name="rotor_speed_cmd[2]"/>
            <Variable simulator="plant" name="rotor_speed_cmd[2]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ctrl" name="rotor_speed_cmd[3]"/>
            <Variable simulator="plant" name="rotor_speed_cmd[3]"/>
        </VariableConnection>
        <VariableConnection>
            <Variable simulator="ctrl" name="rotor_speed_cmd[4]"/>
            <Variable simulator="plant" name="rotor_speed_cmd[4]"/>
        </VariableConnection>
    </Connections>
</OspSystemStructure>
