"""The Reference FMU's `minsnap` trajectory against RotorPy's `MinSnap` (rotorpy 3.0.0,
rotorpy/trajectories/minsnap.py), on the waypoints of scenarios/minsnap.toml.

RotorPy poses, per axis and for the yaw, the quadratic programme: 7th-order polynomials per
segment in the time since the segment's start, minimising the integral of the squared snap
(its matrix H_fun) subject to the positions at both ends of each segment, velocity,
acceleration, jerk and snap continuous at the joins, velocity v_start/v_end and acceleration
and jerk zero at the ends, and one inequality per segment, the velocity at its midpoint at most
v_max (one-sided). It solves it with cvxopt's interior-point method. Ours is the closed-form
optimum of the same problem without the inequality, rest to rest (the clamped spline, which is
C6 at the joins because the optimality conditions add the 5th and 6th derivatives'
continuity). So the test gives RotorPy v_start = v_end = 0 and a v_max (and yaw_rate_max) far
above the path's speeds, so that no inequality is active, and passes RotorPy's own segment times
(distance / v_avg) to our FMU as the waypoints' times. RotorPy's frame has z up: positions are
given to it as (x, -y, -z) and yaw as -yaw, and its outputs converted back.

Tolerances: cvxopt stops at its default tolerances (feastol 1e-7 on the residuals, abstol 1e-7
and reltol 1e-6 on the gap). Read as a bound, the gap alone allows more: for a feasible c,
J(c) - J(c*) = (c - c*)' H (c - c*), so a cost 1e-6 above the optimum leaves snap errors up to
about sqrt(1e-6) = 1e-3 of the snap's RMS. But with no inequality near binding (slacks of about
1e3, so multipliers of gap / slack, about 1e-10) cvxopt's Newton steps solve the equality-
constrained optimality system itself, and we measure agreement to about 1e-10 of each
quantity's largest value (printed with -s). The test asserts 1e-6 of each quantity's largest
value and the cost to 1e-9 relative: four orders above the measured, so that another cvxopt
build passes, while any difference of formulation (end conditions, continuity order, times,
frame) gives differences of order one.
"""

from __future__ import annotations

import tomllib

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi3 import FMU3Slave

rotorpy_minsnap = pytest.importorskip("rotorpy.trajectories.minsnap")

# The thesis vehicle (plant defaults, README's plant table): mass, gravity, thrust coefficient,
# largest rotor speed (8000 rpm).
MASS, GRAVITY, C_T, W_MAX = 1.5, 9.81, 1.3555e-5, 8000 * 2 * np.pi / 60
OUTPUTS = {"xd": 3, "vd": 3, "ad": 3, "jd": 3, "sd": 3, "yawd": 1, "b1d": 3, "db1d": 3, "d2b1d": 3}


def scenario_reference(repo_root):
    text = (repo_root / "scenarios" / "minsnap.toml").read_text()
    start = tomllib.loads(text)["instances"]["ref"]["start"]
    rows = [[float(v) for v in row.split(",")] for row in start["waypoints"].split(";")]
    return np.array(rows), start


class Reference:
    """The Reference FMU (FMI 3.0), stepped to increasing instants, its outputs read there."""

    def __init__(self, dist, unzipdir, parameters):
        path = dist / "Reference-fmi3.fmu"
        description = read_model_description(str(path))
        self.vr = {v.name: v.valueReference for v in description.modelVariables}
        unzipped = extract(str(path), unzipdir=str(unzipdir))
        self.fmu = FMU3Slave(guid=description.guid, unzipDirectory=unzipped,
                             modelIdentifier=description.coSimulation.modelIdentifier, instanceName="ref")
        self.fmu.instantiate()
        self.fmu.enterInitializationMode(startTime=0.0)
        for name, value in parameters.items():
            if isinstance(value, bool):
                self.fmu.setBoolean([self.vr[name]], [value])
            elif isinstance(value, str):
                self.fmu.setString([self.vr[name]], [value])
            else:
                self.fmu.setFloat64([self.vr[name]], [float(value)])
        self.fmu.exitInitializationMode()
        self.now = 0.0

    def sample(self, times):
        out = {name: np.zeros((len(times), n)) for name, n in OUTPUTS.items()}
        for k, t in enumerate(times):
            assert t >= self.now, "the FMU steps forward only"
            if t > self.now:
                self.fmu.doStep(currentCommunicationPoint=self.now, communicationStepSize=t - self.now)
                self.now = t
            for name, n in OUTPUTS.items():
                out[name][k] = self.fmu.getFloat64([self.vr[name]], n)
        return out

    def close(self):
        self.fmu.terminate()
        self.fmu.freeInstance()


def flip(v):
    """Our inertial frame (z down) to RotorPy's (z up), and back: (x, -y, -z)."""
    return np.asarray(v) * np.array([1.0, -1.0, -1.0])


def gauss_nodes(knots, order=5):
    """Gauss-Legendre nodes and weights on every segment (exact for degree 2 order - 1)."""
    x, w = np.polynomial.legendre.leggauss(order)
    nodes, weights = [], []
    for a, b in zip(knots[:-1], knots[1:]):
        nodes.extend(0.5 * (b - a) * x + 0.5 * (a + b))
        weights.extend(0.5 * (b - a) * w)
    return np.array(nodes), np.array(weights)


def test_minsnap_equals_rotorpy(dist, tmp_path, repo_root):
    waypoints, _ = scenario_reference(repo_root)
    points, yaw = waypoints[:, 1:4], waypoints[:, 4]
    # RotorPy allocates the times from v_avg (distance / v_avg); no inequality may bind.
    traj = rotorpy_minsnap.MinSnap(flip(points), -yaw, yaw_rate_max=1e3, v_max=1e3, v_avg=2.0,
                                   v_start=[0, 0, 0], v_end=[0, 0, 0], verbose=False)
    knots = traj.t_keyframes
    assert len(knots) == len(points), "RotorPy dropped a waypoint closer than 0.1 m to the one before"
    table = "; ".join(",".join(repr(float(v)) for v in [t, *p, y]) for t, p, y in zip(knots, points, yaw))
    parameters = {"trajectory": "minsnap", "waypoints": table}
    ref = Reference(dist, tmp_path / "instants", parameters)
    # 1,000 instants from the start to just before the end, where ours stands still from then
    # on and RotorPy holds its last polynomial's value at the end (its snap there is not zero).
    times = np.linspace(0.0, knots[-1], 1000, endpoint=False)
    ours = ref.sample(times)
    ref.close()
    nodes, weights = gauss_nodes(knots)
    ref = Reference(dist, tmp_path / "nodes", parameters)
    snap_at_nodes = ref.sample(nodes)["sd"]
    ref.close()

    theirs = {key: np.zeros((len(times), 3)) for key in ["x", "x_dot", "x_ddot", "x_dddot", "x_ddddot"]}
    their_yaw = np.zeros((len(times), 3))
    for k, t in enumerate(times):
        flat = traj.update(t)
        for key in theirs:
            theirs[key][k] = flip(flat[key])
        their_yaw[k] = [-flat["yaw"], -flat["yaw_dot"], -flat["yaw_ddot"]]

    # Yaw and its rates from our heading: b1d = (cos, sin, 0), db1d = psi' (-sin, cos, 0),
    # d2b1d = psi'' (-sin, cos, 0) - psi'^2 b1d.
    across = np.stack([-np.sin(ours["yawd"][:, 0]), np.cos(ours["yawd"][:, 0]), np.zeros(len(times))], axis=1)
    our_yaw = np.stack([ours["yawd"][:, 0], np.sum(ours["db1d"] * across, axis=1),
                        np.sum(ours["d2b1d"] * across, axis=1)], axis=1)

    print()
    pairs = [("xd", "x"), ("vd", "x_dot"), ("ad", "x_ddot"), ("jd", "x_dddot"), ("sd", "x_ddddot")]
    for ours_key, their_key in pairs:
        scale = np.max(np.linalg.norm(ours[ours_key], axis=1))
        worst = np.max(np.linalg.norm(ours[ours_key] - theirs[their_key], axis=1))
        print(f"{ours_key}: largest |ours - RotorPy| {worst:.3e} of a largest |{ours_key}| {scale:.3f}")
        assert worst <= 1e-6 * scale, ours_key
    for order, name in enumerate(["yaw", "yaw rate", "yaw acceleration"]):
        scale = np.max(np.abs(our_yaw[:, order]))
        worst = np.max(np.abs(our_yaw[:, order] - their_yaw[:, order]))
        print(f"{name}: largest |ours - RotorPy| {worst:.3e} of a largest {scale:.3f}")
        assert worst <= 1e-6 * scale, name

    # The cost, ours by Gauss-Legendre on the FMU's snap (exact for the degree-6 integrand),
    # RotorPy's from its coefficients.
    our_cost = float(np.sum(weights * np.sum(snap_at_nodes**2, axis=1)))
    their_cost = 0.0
    for i, dt in enumerate(traj.delta_t):
        for axis in range(3):
            square = np.polyint(np.polymul(traj.x_ddddot_poly[i, axis], traj.x_ddddot_poly[i, axis]))
            their_cost += np.polyval(square, dt) - np.polyval(square, 0.0)
    print(f"cost: ours {our_cost:.9g}, RotorPy {their_cost:.9g} m^2/s^7, relative {our_cost / their_cost - 1:.2e}")
    # The optimum: RotorPy's interior point can only come down to it from above.
    assert abs(our_cost / their_cost - 1) < 1e-9
    assert our_cost <= their_cost * (1 + 1e-9)


def test_scenario_path_peaks_and_thrust(dist, tmp_path, repo_root):
    _, start = scenario_reference(repo_root)
    parameters = {"trajectory": start["trajectory"], "waypoints": start["waypoints"],
                  "allocate_times": start["allocate_times"], "v_max": start["v_max"]}
    ref = Reference(dist, tmp_path / "scenario", parameters)
    times = np.arange(0.0, 13.0, 1e-3)
    out = ref.sample(times)
    ref.close()
    speed, accel, jerk = (np.max(np.linalg.norm(out[k], axis=1)) for k in ["vd", "ad", "jd"])
    # The collective a perfect tracker needs, m |g e3 - a| (z down), against the rotors' 4 cT w_max^2.
    needed = MASS * np.linalg.norm(GRAVITY * np.array([0.0, 0.0, 1.0]) - out["ad"], axis=1)
    available = 4 * C_T * W_MAX**2
    print(f"\nlargest speed {speed:.3f} m/s, acceleration {accel:.3f} m/s^2, jerk {jerk:.3f} m/s^3; "
          f"collective needed at most {needed.max():.2f} N of {available:.2f} N")
    # Times allocated so that the largest speed is v_max (sampled: just below).
    assert start["v_max"] * (1 - 1e-4) < speed <= start["v_max"] * (1 + 1e-9)
    assert needed.max() < 0.6 * available
    # Rest to rest: standing still at the start and after the end.
    assert np.all(np.linalg.norm(out["vd"][[0, -1]], axis=1) < 1e-9)
