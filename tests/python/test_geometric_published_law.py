"""The GeometricController FMU computes the published law (Lee, Leok and McClamroch 2010, in the
thesis' form) with every parameter at its default, for any state however far from the
reference: one sample through fmpy, FMI 2.0 and 3.0, against the NumPy implementation of
geometric_law.py, written from the paper. Each augmentation is a parameter that changes what
its description says, and an invalid value is refused naming the parameter."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controller_fmu import ControllerFmu, Refused
from geometric_law import E3, Vehicle, law

STATES = 1000
GAINS = ("kx", "kv", "kR", "kOmega")


def random_rotation(rng):
    q = rng.normal(size=4)
    w, x, y, z = q / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def random_ball(rng, radius):
    """A point uniform in the ball of `radius`."""
    u = rng.normal(size=3)
    return u / np.linalg.norm(u) * radius * rng.uniform() ** (1 / 3)


def random_inputs(rng):
    """A state up to 100 m from the reference at up to 50 m/s, any attitude, rates up to 20 rad/s,
    and any reference derivatives."""
    b1d = rng.normal(size=3)
    xd = rng.uniform(-50, 50, size=3)
    return {
        "x": xd + random_ball(rng, 100.0),
        "v": random_ball(rng, 50.0),
        "R": random_rotation(rng),
        "Omega": random_ball(rng, 20.0),
        "xd": xd,
        "vd": random_ball(rng, 10.0),
        "ad": random_ball(rng, 20.0),
        "jd": random_ball(rng, 50.0),
        "sd": random_ball(rng, 200.0),
        "b1d": b1d / np.linalg.norm(b1d),
        "db1d": random_ball(rng, 3.0),
        "d2b1d": random_ball(rng, 10.0),
    }


def reference_of(inputs):
    return {k: inputs[k] for k in ("xd", "vd", "ad", "jd", "sd", "b1d", "db1d", "d2b1d")}


def state_of(inputs):
    return {k: inputs[k] for k in ("x", "v", "R", "Omega")}


def vehicle_of(fmu: ControllerFmu, layout=0) -> Vehicle:
    """The controller's vehicle model as its description declares it."""
    return Vehicle(m=fmu.start("m"), J=fmu.start("J").reshape(3, 3), g=fmu.start("g"), d=fmu.start("d"),
                   cT=fmu.start("cT"), cQ=fmu.start("cQ"), w_min=fmu.start("w_min"), w_max=fmu.start("w_max"),
                   layout=layout)


def published(fmu, inputs, layout, normalised):
    gains = {k: fmu.start(k) for k in GAINS}
    return law(state_of(inputs), reference_of(inputs), vehicle_of(fmu, layout), gains, normalised)


def fmu_path(dist, fmi):
    return dist / f"GeometricController-fmi{fmi}.fmu"


@pytest.fixture(params=[2, 3], ids=["fmi2", "fmi3"])
def fmi(request):
    return request.param


def controller(dist, fmi, tmp_path, **parameters):
    fmu = ControllerFmu(fmu_path(dist, fmi), tmp_path / f"unzipped-{len(list(tmp_path.iterdir()))}", parameters)
    fmu.initialise()
    return fmu


@pytest.mark.parametrize("convention", [0, 1], ids=["normalised", "lee_units"])
@pytest.mark.parametrize("layout", [0, 1], ids=["plus", "x"])
def test_every_sample_is_the_published_law_at_the_defaults(dist, fmi, tmp_path, convention, layout):
    rng = np.random.default_rng(2010 + 10 * fmi + 2 * convention + layout)
    fmu = controller(dist, fmi, tmp_path, gain_convention=convention, layout=layout)
    worst = {"f": 0.0, "M": 0.0, "Omegac": 0.0, "dOmegac": 0.0, "w": 0.0}
    saturated = 0
    try:
        for k in range(STATES // 4):
            inputs = random_inputs(rng)
            out = fmu.sample(inputs)
            ref = published(fmu, inputs, layout, normalised=convention == 0)
            errors = {
                "f": abs(out["f"] - ref.f) / ref.A_norm,
                "M": np.max(np.abs(out["M"] - ref.M)) / ref.terms,
                "Omegac": np.max(np.abs(out["Omegac"] - ref.Omegac)) / max(np.linalg.norm(ref.Omegac), 1.0),
                "dOmegac": np.max(np.abs(out["dOmegac"] - ref.dOmegac)) / max(np.linalg.norm(ref.dOmegac), 1.0),
            }
            for name, e in errors.items():
                worst[name] = max(worst[name], e)
                assert e <= 1e-12, f"state {k}: {name} differs by {e:.3g} (relative)\n{inputs}\n{out}"
            assert np.max(np.abs(out["Rc"] - ref.Rc)) <= 1e-12, f"state {k}: Rc\n{out['Rc']}\n{ref.Rc}"
            # The rotor commands are the mixer inverse of (f, M), each rotor clipped to its limits.
            w_scale = vehicle_of(fmu).w_max
            dw = np.max(np.abs(out["rotor_speed_cmd"] - ref.rotor_speed_cmd)) / w_scale
            worst["w"] = max(worst["w"], dw)
            assert dw <= 1e-9, f"state {k}: rotor commands {out['rotor_speed_cmd']} vs {ref.rotor_speed_cmd}"
            saturated += out["saturated"]
    finally:
        fmu.close()
    # So far from the reference nearly every sample saturates the rotors: the clipping is tested.
    assert saturated > STATES // 8, saturated
    print(f"worst relative differences: {worst}")


def shaped_demand(fmu, out, inputs):
    """The PD part Kx ex + Kv ev of the thrust vector the FMU used, recovered from its outputs:
    b3c = A/|A| is Rc's third column and f = A . R e3."""
    b3c = out["Rc"][:, 2]
    A = b3c * out["f"] / (b3c @ (inputs["R"] @ E3))
    m, g = fmu.start("m"), fmu.start("g")
    return A - m * g * E3 + m * inputs["ad"]


def test_the_recovery_shaping_changes_the_law_and_keeps_its_bounds(dist, fmi, tmp_path):
    rng = np.random.default_rng(7 + fmi)
    plain = controller(dist, fmi, tmp_path)
    shaped = controller(dist, fmi, tmp_path, recovery_shaping=True)
    m = shaped.start("m")
    kv = m * shaped.start("kv")
    bound_v, bound_a = shaped.start("max_speed_vertical"), shaped.start("max_accel_horizontal")
    differ, counted = 0, 0
    try:
        for _ in range(STATES):
            inputs = random_inputs(rng)
            a, b = plain.sample(inputs), shaped.sample(inputs)
            if abs(b["Rc"][:, 2] @ (inputs["R"] @ E3)) < 0.1:
                continue  # A is not recovered well from f when b3c is nearly horizontal in the body
            counted += 1
            differ += not np.array_equal(a["M"], b["M"])
            pd = shaped_demand(shaped, b, inputs)
            ev = inputs["v"] - inputs["vd"]
            # |horizontal demand| < m max_accel_horizontal; the vertical one is kv (ev + vc) with
            # |vc| < max_speed_vertical.
            assert np.linalg.norm(pd[:2]) <= m * bound_a * (1 + 1e-9), (pd, inputs)
            assert abs(pd[2] - kv[2] * ev[2]) <= kv[2] * bound_v * (1 + 1e-9) + 1e-9 * abs(pd[2]), (pd, inputs)
    finally:
        plain.close()
        shaped.close()
    # Nearly every state this far from the reference is beyond a knee.
    assert counted > STATES // 2 and differ > 0.95 * counted, (differ, counted)


# A state 30 m off sideways, level and at rest: the published law asks for 12.6 * 30 m/s^2.
FAR = {
    "x": np.array([30.0, 0.0, 0.0]), "v": np.zeros(3), "R": np.eye(3), "Omega": np.zeros(3),
    "xd": np.zeros(3), "vd": np.zeros(3), "ad": np.zeros(3), "jd": np.zeros(3), "sd": np.zeros(3),
    "b1d": np.array([1.0, 0.0, 0.0]), "db1d": np.zeros(3), "d2b1d": np.zeros(3),
}


def tilt(out):
    b3c = out["Rc"][:, 2]
    return math.atan2(np.linalg.norm(b3c[:2]), b3c[2])


def with_changes(base, **changes):
    out = {k: np.array(v, dtype=float) for k, v in base.items()}
    out.update({k: np.array(v, dtype=float) for k, v in changes.items()})
    return out


def test_each_shaping_bound_moves_what_it_bounds(dist, fmi, tmp_path):
    on = {"recovery_shaping": True}
    base = controller(dist, fmi, tmp_path, **on)
    m, kv = base.start("m"), base.start("kv")[0] * base.start("m")
    try:
        # Far off sideways at rest: the horizontal demand is kv times the velocity command,
        # bounded by max_speed_horizontal (1 m/s: kv * 1 = 8.4 N, below the acceleration knee).
        slow = controller(dist, fmi, tmp_path, max_speed_horizontal=1.0, **on)
        pd = shaped_demand(slow, slow.sample(FAR), FAR)
        assert 0.99 * kv < pd[0] <= kv * (1 + 1e-12), pd
        slow.close()
        # ... and by m max_accel_horizontal when that is lower (3 m/s^2).
        gentle = controller(dist, fmi, tmp_path, max_accel_horizontal=3.0, **on)
        pd = shaped_demand(gentle, gentle.sample(FAR), FAR)
        assert 0.99 * m * 3.0 < np.linalg.norm(pd[:2]) <= m * 3.0 * (1 + 1e-12), pd
        gentle.close()
        # 30 m low: the climb rate asked for is bounded by max_speed_vertical.
        low = with_changes(FAR, x=[0.0, 0.0, 30.0])
        for bound in (1.0, 2.0):
            c = controller(dist, fmi, tmp_path, max_speed_vertical=bound, **on)
            pd = shaped_demand(c, c.sample(low), low)
            assert 0.99 * kv * bound < pd[2] <= kv * bound * (1 + 1e-12), (bound, pd)
            c.close()
        # 0.3 m off: inside the default knee (0.68 m/s of velocity command against 0.7 * 3),
        # beyond a knee of 0.2 (0.6 m/s).
        near = with_changes(FAR, x=[0.3, 0.0, 0.0])
        plain = controller(dist, fmi, tmp_path)
        assert np.array_equal(base.sample(near)["M"], plain.sample(near)["M"])
        knee = controller(dist, fmi, tmp_path, shaping_knee=0.2, **on)
        assert not np.array_equal(knee.sample(near)["M"], plain.sample(near)["M"])
        knee.close()
        # Rolled 100 deg (Psi = 1.17): the attitude error is steepened beyond shaping_knee_psi = 1,
        # not beyond 1.5.
        rolled = with_changes(FAR, x=np.zeros(3), R=[[1, 0, 0], [0, math.cos(1.745), -math.sin(1.745)],
                                                   [0, math.sin(1.745), math.cos(1.745)]])
        plain_m = plain.sample(rolled)["M"]
        assert abs(base.sample(rolled)["M"][0]) > 1.05 * abs(plain_m[0])
        late = controller(dist, fmi, tmp_path, shaping_knee_psi=1.5, **on)
        assert np.array_equal(late.sample(rolled)["M"], plain_m)
        late.close()
        plain.close()
    finally:
        base.close()


def test_the_thrust_limits_bound_the_tilt_and_the_least_thrust(dist, fmi, tmp_path):
    plain = controller(dist, fmi, tmp_path)
    limited = controller(dist, fmi, tmp_path, thrust_limits=True)
    steep = controller(dist, fmi, tmp_path, thrust_limits=True, max_tilt=math.radians(30))
    try:
        assert tilt(plain.sample(FAR)) > math.radians(85)
        assert tilt(limited.sample(FAR)) == pytest.approx(math.radians(60), abs=1e-12)
        assert tilt(steep.sample(FAR)) == pytest.approx(math.radians(30), abs=1e-12)
        # Asked to fall faster than g: the published law points the thrust up (b3c up, f < 0 at
        # level attitude); the limits keep it upright at min_thrust_fraction of the weight.
        falling = with_changes(FAR, x=[0.0, 0.0, -10.0])
        assert plain.sample(falling)["Rc"][2, 2] < 0 and plain.sample(falling)["f"] < 0
        m, g = limited.start("m"), limited.start("g")
        for fraction in (0.1, 0.5):
            c = controller(dist, fmi, tmp_path, thrust_limits=True, min_thrust_fraction=fraction)
            out = c.sample(falling)
            assert out["Rc"][2, 2] == pytest.approx(1.0, abs=1e-12)
            assert out["f"] == pytest.approx(fraction * m * g, rel=1e-12)
            c.close()
    finally:
        for c in (plain, limited, steep):
            c.close()


def test_the_allocation_mode_keeps_the_moment_first(dist, fmi, tmp_path):
    # Upside down at hover: the law asks for a negative thrust and a moment to turn over.
    upside_down = with_changes(FAR, x=np.zeros(3), R=np.diag([1.0, -1.0, -1.0]) @ np.array(
        [[1, 0, 0], [0, math.cos(0.1), -math.sin(0.1)], [0, math.sin(0.1), math.cos(0.1)]]))
    clip = controller(dist, fmi, tmp_path)
    priority = controller(dist, fmi, tmp_path, allocation=1)
    try:
        a, b = clip.sample(upside_down), priority.sample(upside_down)
        assert a["f"] < 0 and np.array_equal(a["M"], b["M"])
        # Clipped rotor by rotor, a negative demand gives every rotor w_min and no moment at all.
        assert np.all(a["rotor_speed_cmd"] == clip.start("w_min"))
        assert np.max(np.abs(a["M_alloc"])) < 1e-12
        # With the moment first, the moment is produced with the least positive collective.
        assert np.max(np.abs(b["M_alloc"] - b["M"])) < 1e-9 * np.max(np.abs(b["M"]))
        assert b["f_alloc"] > 0 and a["saturated"] and b["saturated"]
    finally:
        clip.close()
        priority.close()


def test_the_pid_allocates_as_the_thesis_unless_told_otherwise(dist, fmi, tmp_path):
    # Rolled 178 deg at hover: the roll PID asks for more moment than the rotors can give.
    rolled = with_changes(FAR, x=np.zeros(3), R=[[1, 0, 0], [0, math.cos(3.1), -math.sin(3.1)],
                                                [0, math.sin(3.1), math.cos(3.1)]])
    path = dist / f"PidController-fmi{fmi}.fmu"
    clip = ControllerFmu(path, tmp_path / "clip")
    priority = ControllerFmu(path, tmp_path / "priority", {"allocation": 1})
    try:
        for c in (clip, priority):
            c.initialise()
        a, b = clip.sample(rolled), priority.sample(rolled)
        assert np.array_equal(a["M"], b["M"]) and a["saturated"] and b["saturated"]
        vehicle = vehicle_of(clip)
        assert np.allclose(a["rotor_speed_cmd"], vehicle.rotor_speeds(a["f"], a["M"]), rtol=1e-12, atol=0)
        # Moment first: roll and pitch kept (a part of the yaw moment at most given up).
        assert not np.allclose(b["rotor_speed_cmd"], a["rotor_speed_cmd"])
        assert np.max(np.abs(b["M_alloc"][:2] - b["M"][:2])) < 1e-9 * np.max(np.abs(b["M"]))
        assert np.max(np.abs(a["M_alloc"][:2] - a["M"][:2])) > 1e-3
    finally:
        clip.close()
        priority.close()
    fmu = ControllerFmu(path, tmp_path / "refused")
    try:
        with pytest.raises(Refused, match="'allocation'"):
            fmu.set("allocation", 2)
    finally:
        fmu.fmu.freeInstance()


@pytest.mark.parametrize("name, value, when", [
    ("max_tilt", 2.0, "set"),
    ("min_thrust_fraction", -0.1, "set"),
    ("shaping_knee", 1.5, "set"),
    ("shaping_knee_psi", 2.5, "set"),
    ("allocation", 2, "set"),
    ("max_speed_horizontal", -1.0, "set"),
    ("max_speed_horizontal", 0.0, "initialisation"),
    ("max_speed_vertical", 0.0, "initialisation"),
    ("max_accel_horizontal", 0.0, "initialisation"),
    ("shaping_knee", 1.0, "initialisation"),
    ("shaping_knee", 0.0, "initialisation"),
    ("shaping_knee_psi", 0.0, "initialisation"),
    ("max_tilt", 0.0, "initialisation"),
])
def test_an_invalid_value_is_refused_naming_the_parameter(dist, fmi, tmp_path, name, value, when):
    fmu = ControllerFmu(fmu_path(dist, fmi), tmp_path / "unzipped")
    try:
        if when == "set":
            with pytest.raises(Refused, match=f"'{name}'"):
                fmu.set(name, value)
        else:
            fmu.set(name, value)
            with pytest.raises(Refused, match=f"'{name}'"):
                fmu.initialise()
    finally:
        fmu.fmu.freeInstance()
