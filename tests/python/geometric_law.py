"""The geometric tracking controller of Lee, Leok and McClamroch (2010), written in NumPy from the
paper (and the thesis' normalised gains), independently of the Rust code, to check the
GeometricController FMU against.

Frames as the paper and the project have them: inertial z down, body z down, R body to
inertial, thrust along -b3: m dv/dt = m g e3 - f R e3. The law, with ex = x - xd, ev = v - vd:

    A   = Kx ex + Kv ev + m g e3 - m xd''          (the thrust vector f_c R_c e3)
    f   = A . R e3
    b3c = A / |A|,  b2c = (b3c x b1d) / |b3c x b1d|,  b1c = b2c x b3c,  Rc = [b1c b2c b3c]
    eR  = vee(Rc^T R - R^T Rc) / 2,  eOmega = Omega - R^T Rc Omegac
    M   = -KR eR - KOmega eOmega + Omega x J Omega - J (hat(Omega) R^T Rc Omegac - R^T Rc dOmegac)

hat(Omegac) = Rc^T dRc/dt and hat(dOmegac) = d/dt (Rc^T dRc/dt). The derivatives of A come
from the paper's appendix: d/dt ev = g e3 - (f/m) R e3 - xd''' is the model's prediction,
and its derivative -(df/m) R e3 - (f/m) R hat(Omega) e3 - xd'''' with df = dA . R e3 + A . R
hat(Omega) e3. The thesis' gains are normalised: Kx = m kx, Kv = m kv, KR eR = J (kR * eR),
KOmega eOmega = J (kOmega * eOmega); in the paper's units the gains are used as they are.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

E3 = np.array([0.0, 0.0, 1.0])


def hat(w):
    return np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])


def vee(m):
    return np.array([m[2, 1], m[0, 2], m[1, 0]])


@dataclass
class Vehicle:
    """The controller's model of the vehicle (the thesis' vehicle by default)."""

    m: float = 1.5
    J: np.ndarray = None
    g: float = 9.81
    d: float = 0.25
    cT: float = 1.3555e-5
    cQ: float = 2.667e-7
    w_min: float = 0.0
    w_max: float = 8000 * 2 * np.pi / 60
    layout: int = 0  # 0 plus, 1 X

    def __post_init__(self):
        if self.J is None:
            self.J = np.diag([0.0347563, 0.0458929, 0.0977])

    def mixer(self):
        """Thrusts T1..T4 to (f, tau1, tau2, tau3), from the rotor positions r_i and the thrust
        -T_i b3 acting there (tau = r x F), the reaction torques (cQ/cT) T_i about -b3 for
        rotors 1 and 3, +b3 for 2 and 4."""
        if self.layout == 0:
            positions = [(self.d, 0.0), (0.0, self.d), (-self.d, 0.0), (0.0, -self.d)]
        else:
            s = self.d / np.sqrt(2.0)
            positions = [(s, s), (-s, s), (-s, -s), (s, -s)]
        k = self.cQ / self.cT
        columns = []
        for i, (rx, ry) in enumerate(positions):
            torque = np.cross([rx, ry, 0.0], [0.0, 0.0, -1.0])
            columns.append([1.0, torque[0], torque[1], k * (-1.0 if i % 2 == 0 else 1.0)])
        return np.array(columns).T

    def rotor_speeds(self, f, moment):
        """The thesis' allocation: the mixer inverse, each squared speed clipped to its limits."""
        thrusts = np.linalg.solve(self.mixer(), np.concatenate([[f], moment]))
        squared = np.clip(thrusts / self.cT, self.w_min**2, self.w_max**2)
        return np.sqrt(squared)


def unit_with_derivatives(u, du, d2u):
    """u/|u| and its first two time derivatives."""
    n = np.linalg.norm(u)
    ud, udu = u @ du, du @ du + u @ d2u
    b = u / n
    db = du / n - u * ud / n**3
    d2b = d2u / n - 2.0 * du * ud / n**3 - u * udu / n**3 + 3.0 * u * ud**2 / n**5
    return b, db, d2b


@dataclass
class Sample:
    f: float
    M: np.ndarray
    Rc: np.ndarray
    Omegac: np.ndarray
    dOmegac: np.ndarray
    eR: np.ndarray
    eOmega: np.ndarray
    rotor_speed_cmd: np.ndarray
    A_norm: float  # |A|, the scale of f
    terms: float  # the largest magnitude among the summands of M, the scale of M


def law(state, reference, vehicle: Vehicle, gains, normalised: bool) -> Sample:
    """One sample of the law. `state`: x, v, R, Omega; `reference`: xd, vd, ad, jd, sd, b1d,
    db1d, d2b1d; `gains`: kx, kv, kR, kOmega (3-vectors)."""
    x, v, R, Om = state["x"], state["v"], state["R"], state["Omega"]
    m, g, J = vehicle.m, vehicle.g, vehicle.J
    kx, kv, kR, kOm = (np.asarray(gains[k], dtype=float) for k in ("kx", "kv", "kR", "kOmega"))
    Kx, Kv = (m * kx, m * kv) if normalised else (kx, kv)

    ex, ev = x - reference["xd"], v - reference["vd"]
    A = Kx * ex + Kv * ev + m * g * E3 - m * reference["ad"]
    b3 = R @ E3
    f = A @ b3
    # The model's prediction of the acceleration error and of its derivative.
    ea = g * E3 - (f / m) * b3 - reference["ad"]
    dA = Kx * ev + Kv * ea - m * reference["jd"]
    db3 = R @ hat(Om) @ E3
    df = dA @ b3 + A @ db3
    ej = -(df / m) * b3 - (f / m) * db3 - reference["jd"]
    d2A = Kx * ea + Kv * ej - m * reference["sd"]

    b3c, db3c, d2b3c = unit_with_derivatives(A, dA, d2A)
    b1d, db1d, d2b1d = reference["b1d"], reference["db1d"], reference["d2b1d"]
    C = np.cross(b3c, b1d)
    dC = np.cross(db3c, b1d) + np.cross(b3c, db1d)
    d2C = np.cross(d2b3c, b1d) + 2.0 * np.cross(db3c, db1d) + np.cross(b3c, d2b1d)
    b2c, db2c, d2b2c = unit_with_derivatives(C, dC, d2C)
    b1c = np.cross(b2c, b3c)
    db1c = np.cross(db2c, b3c) + np.cross(b2c, db3c)
    d2b1c = np.cross(d2b2c, b3c) + 2.0 * np.cross(db2c, db3c) + np.cross(b2c, d2b3c)
    Rc = np.column_stack([b1c, b2c, b3c])
    dRc = np.column_stack([db1c, db2c, db3c])
    d2Rc = np.column_stack([d2b1c, d2b2c, d2b3c])
    Omc = vee(Rc.T @ dRc)
    dOmc = vee(dRc.T @ dRc + Rc.T @ d2Rc)

    eR = 0.5 * vee(Rc.T @ R - R.T @ Rc)
    eOm = Om - R.T @ Rc @ Omc
    kR_eR = J @ (kR * eR) if normalised else kR * eR
    kOm_eOm = J @ (kOm * eOm) if normalised else kOm * eOm
    gyro = np.cross(Om, J @ Om)
    feed = -J @ (hat(Om) @ R.T @ Rc @ Omc - R.T @ Rc @ dOmc)
    M = -kR_eR - kOm_eOm + gyro + feed
    terms = max(np.linalg.norm(t) for t in (kR_eR, kOm_eOm, gyro, feed))
    return Sample(f, M, Rc, Omc, dOmc, eR, eOm, vehicle.rotor_speeds(f, M), np.linalg.norm(A), terms)
