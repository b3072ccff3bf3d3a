"""The plant's rotor aerodynamics and RotorPy's Hummingbird flight, checked against RotorPy 3.0.0
itself (pinned in requirements.txt).

Frames: RotorPy's inertial frame is z up and its body frame x forward, y left, z up; ours are
z down and x forward, y right, z down. Both are ours turned by pi about x, P = diag(1, -1, -1), a
rotation: vectors map by P, rotation matrices by P R P, and every cross product keeps its form.
Layout 2 numbers the rotors as RotorPy does, so rotor i is RotorPy's rotor i."""

import copy
import csv
import subprocess
from pathlib import Path

import fmpy
import numpy as np
import pytest
from fmpy.fmi2 import FMU2Slave
from rotorpy.controllers.quadrotor_control import SE3Control
from rotorpy.trajectories.circular_traj import ThreeDCircularTraj
from rotorpy.vehicles.hummingbird_params import quad_params
from rotorpy.vehicles.multirotor import Multirotor
from scipy.spatial.transform import Rotation

import geometric_law

P = np.diag([1.0, -1.0, -1.0])
SCENARIOS = Path(__file__).resolve().parents[2] / "scenarios"

# RotorPy's Hummingbird with a flapping moment (its own k_flap is 0), so that every term counts.
PARAMS = dict(quad_params, k_flap=2e-6)


class Plant:
    """The QuadrotorPlant FMU (FMI 2.0) held in initialisation mode: its outputs show the state
    its parameters set, so each sample is one set call and one get call."""

    def __init__(self, dist: Path, tmp: Path):
        path = dist / "QuadrotorPlant-fmi2.fmu"
        md = fmpy.read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in md.modelVariables}
        unzipped = fmpy.extract(str(path), unzipdir=str(tmp / "plant"))
        self.fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipped, modelIdentifier="QuadrotorPlant",
                             instanceName="plant")
        self.fmu.instantiate()
        self.fmu.setupExperiment(startTime=0.0)
        self.fmu.enterInitializationMode()
        fixed = {"m": PARAMS["mass"], "J[1,1]": PARAMS["Ixx"], "J[2,2]": PARAMS["Iyy"], "J[3,3]": PARAMS["Izz"],
                 "d": 0.17, "cT": PARAMS["k_eta"], "cQ": PARAMS["k_m"], "w_max": PARAMS["rotor_speed_max"],
                 "drag_body[1]": PARAMS["c_Dx"], "drag_body[2]": PARAMS["c_Dy"], "drag_body[3]": PARAMS["c_Dz"],
                 "rotor_drag_xy": PARAMS["k_d"], "rotor_drag_z": PARAMS["k_z"],
                 "translational_lift": PARAMS["k_h"], "flap_moment": PARAMS["k_flap"],
                 "chi[1]": 0.0, "chi[2]": 0.0, "chi[3]": 0.0}
        self.set(fixed)
        self.fmu.setInteger([self.vr["layout"]], [2])
        self.fmu.setBoolean([self.vr["wind_enable"]], [True])

    def set(self, values: dict):
        self.fmu.setReal([self.vr[k] for k in values], list(values.values()))

    def get(self, name: str, n: int) -> np.ndarray:
        return np.array(self.fmu.getReal([self.vr[f"{name}[{i + 1}]"] for i in range(n)]))

    def wrench(self, rpy, v, omega, w, wind):
        values = {f"rpy0[{i + 1}]": rpy[i] for i in range(3)}
        values.update({f"v0[{i + 1}]": v[i] for i in range(3)})
        values.update({f"Omega0[{i + 1}]": omega[i] for i in range(3)})
        values.update({f"wind_mean[{i + 1}]": wind[i] for i in range(3)})
        values.update({f"rotor_speed_cmd[{i + 1}]": w[i] for i in range(4)})
        self.set(values)
        r = np.array(self.fmu.getReal([self.vr[f"R[{i + 1},{j + 1}]"] for i in range(3) for j in range(3)]))
        return r.reshape(3, 3), self.get("force_body", 3), self.get("moment_body", 3)

    def close(self):
        self.fmu.freeInstance()


def rotorpy_wrench(vehicle, r, v, omega, w, wind):
    """RotorPy's body wrench for our state, in our frames."""
    r_rp = P @ r @ P
    airspeed = r_rp.T @ (P @ v - P @ wind)
    force, moment = vehicle.compute_body_wrench(P @ omega, np.asarray(w), airspeed)
    return P @ force, P @ moment


def relative_errors(dist, tmp, vehicle, n=1000, seed=31):
    rng = np.random.default_rng(seed)
    plant = Plant(dist, tmp)
    errors = []
    try:
        for _ in range(n):
            rpy = rng.uniform([-1.0, -1.0, -np.pi], [1.0, 1.0, np.pi])
            v, omega, wind = rng.uniform(-5, 5, 3), rng.uniform(-3, 3, 3), rng.uniform(-4, 4, 3)
            w = rng.uniform(200.0, 1500.0, 4)
            r, force, moment = plant.wrench(rpy, v, omega, w, wind)
            f_rp, m_rp = rotorpy_wrench(vehicle, r, v, omega, w, wind)
            errors.append((np.linalg.norm(force - f_rp) / np.linalg.norm(f_rp),
                           np.linalg.norm(moment - m_rp) / np.linalg.norm(m_rp)))
    finally:
        plant.close()
    return np.array(errors)


def test_forces_and_moments_equal_rotorpys_for_1000_random_states(dist, tmp_path):
    """Attitudes, velocities, body rates, rotor speeds and winds at random: the plant's total
    body force and moment equal RotorPy's Multirotor.compute_body_wrench (aero=True) to 1e-9
    relative; the rotor positions differ by RotorPy's rounding of 1/sqrt(2) (0.70710678118), 1e-11."""
    vehicle = Multirotor(PARAMS, aero=True)
    errors = relative_errors(dist, tmp_path, vehicle)
    assert errors[:, 0].max() < 1e-9, errors[:, 0].max()
    assert errors[:, 1].max() < 1e-9, errors[:, 1].max()


def test_a_wrong_flapping_sign_is_caught(dist, tmp_path):
    """The comparison can fail: against a RotorPy vehicle whose k_flap has the other sign the
    moments differ by far more than the tolerance, and with RotorPy's aerodynamics off so do the
    forces."""
    flipped = Multirotor(dict(PARAMS, k_flap=-PARAMS["k_flap"]), aero=True)
    errors = relative_errors(dist, tmp_path, flipped, n=50)
    assert errors[:, 1].max() > 1e-3
    assert errors[:, 0].max() < 1e-9
    bare = Multirotor(PARAMS, aero=False)
    assert relative_errors(dist, tmp_path, bare, n=50)[:, 0].min() > 1e-3


def quadfmi_flight(quadfmi_bin, dist, tmp, stop, plant_start=""):
    """scenarios/hummingbird_circle.toml through our master, with the FMUs of `dist` and the
    TOML lines `plant_start` added to the plant's start values."""
    text = (SCENARIOS / "hummingbird_circle.toml").read_text()
    text = text.replace('"../dist/', f'"{dist.resolve()}/').replace('"vehicles/', f'"{SCENARIOS}/vehicles/')
    text = text.replace("stop = 10.0", f"stop = {stop}")
    assert text.count("[instances.plant.start]\n") == 1
    text = text.replace("[instances.plant.start]\n", f"[instances.plant.start]\n{plant_start}\n")
    system = tmp / "hummingbird_circle.toml"
    system.write_text(text)
    out = tmp / "flight.csv"
    subprocess.run([str(quadfmi_bin), "run", str(system), "--output", str(out), "--quiet"], check=True,
                   capture_output=True)
    with out.open() as f:
        reader = csv.reader(f)
        header = next(reader)
        rows = np.array([[float(v) for v in r] for r in reader])
    col = {name: i for i, name in enumerate(header)}
    x = rows[:, [col[f"plant.x[{i}]"] for i in (1, 2, 3)]]
    w = rows[:, [col[f"plant.rotor_speed[{i}]"] for i in (1, 2, 3, 4)]]
    return rows[:, col["time"]], x, w


class LeeControl:
    """Our controller's law (Lee et al. 2010 with the desired rate and its derivative from the
    reference's jerk and snap; tests/python/geometric_law.py, written from the paper) in
    RotorPy's controller interface, frames converted, with SE3Control's gains and the rotor
    allocation of RotorPy's Hummingbird."""

    def __init__(self, params):
        self.se3 = SE3Control(params)
        self.vehicle = geometric_law.Vehicle(m=params["mass"], J=np.diag([params["Ixx"], params["Iyy"], params["Izz"]]),
                                             cT=params["k_eta"], cQ=params["k_m"])
        self.gains = {"kx": self.se3.kp_pos, "kv": self.se3.kd_pos, "kR": np.repeat(self.se3.kp_att, 3),
                      "kOmega": np.repeat(self.se3.kd_att, 3)}

    def update(self, t, state, flat):
        r = P @ Rotation.from_quat(state["q"]).as_matrix() @ P
        ours = {"x": P @ state["x"], "v": P @ state["v"], "R": r, "Omega": P @ state["w"]}
        reference = {k: P @ flat[key] for k, key in
                     [("xd", "x"), ("vd", "x_dot"), ("ad", "x_ddot"), ("jd", "x_dddot"), ("sd", "x_ddddot")]}
        reference.update(b1d=np.array([1.0, 0.0, 0.0]), db1d=np.zeros(3), d2b1d=np.zeros(3))
        sample = geometric_law.law(ours, reference, self.vehicle, self.gains, normalised=True)
        thrusts = self.se3.TM_to_f @ np.concatenate([[sample.f], P @ sample.M])
        return {"cmd_motor_speeds": np.sign(thrusts) * np.sqrt(np.abs(thrusts) / self.vehicle.cT)}


def rotorpy_flight(stop, dt=0.002, integrator=None, control=SE3Control):
    """RotorPy's simulation loop (rotorpy.simulate without sensors or estimator): the controller
    (SE3Control by default) on the true state every dt, its motor speeds held over
    Multirotor.step (solve_ivp)."""
    params = copy.deepcopy(quad_params)
    traj = ThreeDCircularTraj(center=np.array([0.0, 0.0, 1.0]), radius=np.array([1.0, 1.0, 0.0]),
                              freq=np.array([0.2, 0.2, 0.0]))
    controller = control(params)
    state = {"x": np.array([1.0, 0.0, 1.0]), "v": np.array([0.0, 2 * np.pi * 0.2, 0.0]),
             "q": np.array([0.0, 0.0, 0.0, 1.0]), "w": np.zeros(3), "wind": np.zeros(3), "rotor_speeds": np.zeros(4)}
    first = controller.update(0.0, state, traj.update(0.0))["cmd_motor_speeds"]
    state["rotor_speeds"] = np.clip(first, params["rotor_speed_min"], params["rotor_speed_max"])
    vehicle = Multirotor(params, initial_state=state, aero=True, integrator_kwargs=integrator)
    steps = int(round(stop / dt))
    t, x, w = [0.0], [P @ state["x"]], [state["rotor_speeds"].copy()]
    for k in range(steps):
        control = controller.update(k * dt, state, traj.update(k * dt))
        state = vehicle.step(state, control, dt)
        t.append((k + 1) * dt)
        x.append(P @ state["x"])
        w.append(state["rotor_speeds"].copy())
    return np.array(t), np.array(x), np.array(w)


def test_the_hummingbird_circle_follows_rotorpys_flight(dist, quadfmi_bin, tmp_path):
    """One turn of RotorPy's circle (5 s) with RotorPy's Hummingbird, its aerodynamics and
    SE3Control's gains: our FMUs through our master against RotorPy's simulator (Multirotor.step,
    solve_ivp RK45 at rtol = atol = 1e-9 so that its integration error does not hide the rest).

    - With our controller's law driving RotorPy's Multirotor (LeeControl), the flights agree to
      1.7e-9 m (measured): plant, aerodynamics, motor lag (exact exponential here, integrated by
      RK45 there) and sampling are the same; what is left is the integrators' error (RK4 at 1 ms,
      RK45 to 1e-9). Bound 1e-7 m.
    - With `aero_hold` (the aerodynamics worked out once per 1 ms step and held over its RK4
      stages, first order in them) the same comparison gives 5.9e-5 m (measured): the price of
      holding them, small against the 10 cm the vehicle tracks to. Bounds 1e-6 and 2e-4 m.
    - With SE3Control itself they differ by 4.9 cm (measured; RMS 4.4 cm), all of it the law:
      SE3Control takes the desired body rate as (0, 0, yaw rate) and has no feed-forward, ours
      has Lee's desired rate and its derivative from the reference's jerk and snap. On this circle
      the commanded attitude turns at 0.2 rad/s, so SE3Control's attitude lags by about
      kd_att/kp_att times that (0.017 rad, 0.08 N of misdirected thrust), which is what its
      position error differs by. Bound 6 cm.
    Both track within 11 cm: the rotor drag (0.28 N at 1.26 m/s against the vehicle's 4.9 N) is
    what the gains leave as a steady error (ours 10.2 cm)."""
    stop = 5.0
    tight = {"method": "RK45", "rtol": 1e-9, "atol": 1e-9}
    t, x, w = quadfmi_flight(quadfmi_bin, dist, tmp_path, stop)
    t_lee, x_lee, w_lee = rotorpy_flight(stop, integrator=tight, control=LeeControl)
    assert np.allclose(t, t_lee, atol=1e-12)
    same_law = np.linalg.norm(x - x_lee, axis=1).max()
    print(f"our law on RotorPy's Multirotor: max position difference {same_law:.3e} m, "
          f"rotor speeds {np.abs(w - w_lee).max():.3e} rad/s")
    assert same_law < 1e-7
    _, x_held, _ = quadfmi_flight(quadfmi_bin, dist, tmp_path, stop, plant_start="aero_hold = true")
    held = np.linalg.norm(x_held - x_lee, axis=1).max()
    print(f"the same with aero_hold: max position difference {held:.3e} m")
    assert 1e-6 < held < 2e-4
    t_rp, x_rp, w_rp = rotorpy_flight(stop, integrator=tight)
    d = np.linalg.norm(x - x_rp, axis=1)
    rms, worst = float(np.sqrt(np.mean(d ** 2))), float(d.max())
    print(f"SE3Control: max position difference {worst:.3e} m, RMS {rms:.3e} m")
    assert worst < 0.06, (worst, rms)
    # Not the same flight by accident: the laws differ by centimetres, not by nothing.
    assert worst > 0.01
    for track in (x, x_rp):
        assert np.abs(np.hypot(track[:, 0], track[:, 1]) - 1.0).max() < 0.11
        assert np.abs(track[:, 2] + 1.0).max() < 0.01
