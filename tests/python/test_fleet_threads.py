"""Fleets of closed loops (plant, geometric controller, reference per vehicle) in one system,
run by `quadfmi run`: the CSV is the same, byte for byte, when the vehicles are stepped apart
on 1, 2 and 8 threads and when the whole system is stepped tick by tick (`--tick-by-tick`,
every unit visited at every tick); each vehicle of a fleet ends where a vehicle alone does;
two vehicles coupled (one's measured position the other's position command) stay coupled.

2 s of flight each (the thesis schedule: plant at 1 kHz, controller and reference at 50 Hz),
fleets of 1, 2, 64 and 1024 vehicles; about a minute in all."""

import csv
import subprocess
from pathlib import Path

import pytest

CONNECTIONS = [
    ("plant.x_meas", "ctrl.x"), ("plant.v_meas", "ctrl.v"), ("plant.R_meas", "ctrl.R"),
    ("plant.Omega_meas", "ctrl.Omega"), ("ref.xd", "ctrl.xd"), ("ref.vd", "ctrl.vd"),
    ("ref.ad", "ctrl.ad"), ("ref.jd", "ctrl.jd"), ("ref.sd", "ctrl.sd"), ("ref.b1d", "ctrl.b1d"),
    ("ref.db1d", "ctrl.db1d"), ("ref.d2b1d", "ctrl.d2b1d"), ("ref.yawd", "ctrl.yawd"),
    ("ctrl.rotor_speed_cmd", "plant.rotor_speed_cmd"),
]


def fleet_system(dist: Path, vehicles: int, follows: dict[int, int]) -> str:
    """`vehicles` closed loops; vehicle `f` in `follows` takes vehicle `follows[f]`'s measured
    position as its position command instead of its reference's."""
    named = lambda path, i: path.replace(".", f"{i}.", 1)
    lines = ["connections = ["]
    for i in range(vehicles):
        for a, b in CONNECTIONS:
            if i in follows and b == "ctrl.xd":
                lines.append(f'  ["{named("plant.x_meas", follows[i])}", "{named(b, i)}"],')
                continue
            lines.append(f'  ["{named(a, i)}", "{named(b, i)}"],')
    lines.append("]")
    lines.append("record = [" + ", ".join(f'"plant{i}.x", "plant{i}.v"' for i in range(vehicles)) + "]")
    lines.append("\n[master]\nstop = 2.0\nbase_step = 0.001\nrecord_interval = 0.02\n")
    fmu = lambda model: f"{dist.resolve()}/{model}-fmi3.fmu"
    for i in range(vehicles):
        lines.append(
            f'[instances.plant{i}]\nfmu = "{fmu("QuadrotorPlant")}"\nperiod = 0.001\n'
            f'[instances.ctrl{i}]\nfmu = "{fmu("GeometricController")}"\nperiod = 0.02\n'
            f"start = {{ sample_period = 0.02 }}\n"
            f'[instances.ref{i}]\nfmu = "{fmu("Reference")}"\nperiod = 0.02\n'
            f'start = {{ trajectory = "linear" }}\n'
        )
    return "\n".join(lines)


def run_csv(quadfmi_bin: Path, system: Path, out: Path, *flags: str) -> bytes:
    subprocess.run(
        [str(quadfmi_bin), "run", str(system), "--in-process", "--quiet", "-o", str(out), *flags],
        check=True, capture_output=True, text=True,
    )
    return out.read_bytes()


def runs(quadfmi_bin: Path, tmp_path: Path, text: str) -> dict[str, bytes]:
    system = tmp_path / "fleet.toml"
    system.write_text(text)
    modes = {"tick by tick": ["--tick-by-tick"], **{f"{n} threads": ["--threads", str(n)] for n in (1, 2, 8)}}
    return {m: run_csv(quadfmi_bin, system, tmp_path / f"{m.replace(' ', '-')}.csv", *f) for m, f in modes.items()}


def rows(data: bytes) -> list[list[str]]:
    return list(csv.reader(data.decode().splitlines()))


@pytest.mark.parametrize("vehicles", [1, 2, 64, 1024])
def test_a_fleet_gives_the_same_csv_on_any_number_of_threads_and_tick_by_tick(dist, quadfmi_bin, tmp_path, vehicles):
    got = runs(quadfmi_bin, tmp_path, fleet_system(dist, vehicles, {}))
    expected = got.pop("tick by tick")
    table = rows(expected)
    assert len(table) == 1 + 101 and len(table[0]) == 1 + 6 * vehicles
    for mode, data in got.items():
        assert data == expected, f"{vehicles} vehicles, {mode}"
    # Every vehicle flies the lone vehicle's flight, to the last digit.
    lone = [r[1:7] for r in table[1:]]
    assert float(lone[-1][0]) != 0.0
    for i in range(vehicles):
        assert [r[1 + 6 * i:7 + 6 * i] for r in table[1:]] == lone, f"vehicle {i}"


def test_two_coupled_vehicles_beside_a_lone_one_give_the_same_csv(dist, quadfmi_bin, tmp_path):
    # Vehicle 1 is commanded to vehicle 0's measured position; vehicle 2 flies alone.
    got = runs(quadfmi_bin, tmp_path, fleet_system(dist, 3, {1: 0}))
    expected = got.pop("tick by tick")
    for mode, data in got.items():
        assert data == expected, mode
    table = rows(expected)
    # The coupling shows: vehicle 1 does not fly vehicle 2's flight.
    assert [r[7:13] for r in table[1:]] != [r[13:19] for r in table[1:]]
    assert [r[1:7] for r in table[1:]] == [r[13:19] for r in table[1:]]
