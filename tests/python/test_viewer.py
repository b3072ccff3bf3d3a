"""The flight viewer (`quadfmi view`, `quadfmi run --view`) in headless Chromium: pages opened
from file:// with the network off draw their 3D replay and plots, show the recorded values at
the replay's time, play, show every vehicle of a fleet, and say what is wrong with bad inputs.

The browser is Debian's chromium (tests/setup.sh installs it), driven by playwright, which
downloads nothing here. Flights are written as `quadfmi run` writes them: a time column, then
`instance.variable[i]` columns with the shortest text of each double."""

import csv
import io
import math
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

import pytest
from PIL import Image
from playwright.sync_api import sync_playwright

CHROMIUM = os.environ.get("CHROMIUM", "/usr/bin/chromium")
# Offline, no first-run or background traffic, no GPU (WebGL through SwiftShader).
CHROMIUM_ARGS = [
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
]


def write_flight(path: Path, rows: int, dt: float, vehicles=("plant",), nan_from=None, position=True):
    """A helical flight per vehicle (the fleet on a grid, 3 m apart), with attitude, rotor
    thrusts, wind and the desired position of `ref<i>`; returns the rows as written."""
    columns = ["time"]
    for p in vehicles:
        r = "ref" + p[len("plant"):]
        if position:
            columns += [f"{p}.x[{i}]" for i in (1, 2, 3)]
        columns += [f"{p}.rpy[{i}]" for i in (1, 2, 3)] + [f"{p}.rotor_thrust[{i}]" for i in (1, 2, 3, 4)]
        columns += [f"{p}.wind[{i}]" for i in (1, 2, 3)] + [f"{r}.xd[{i}]" for i in (1, 2, 3)]
    table = []
    for k in range(rows):
        t = k * dt
        row = [t]
        for j, _ in enumerate(vehicles):
            ox, oy = (j % 8) * 3.0, (j // 8) * 3.0
            x = [ox + 2 * math.cos(0.5 * t), oy + 2 * math.sin(0.5 * t), -0.2 * t - 1 / 3]
            row += (x if position else []) + [0.1 * math.sin(t), 0.05 * math.cos(t), 0.5 * t]
            row += [3.6 + math.sin(t + i) for i in range(4)] + [1.0, 0.5 * math.sin(t), 0.0] + [x[0] + 0.05, x[1], x[2]]
        if nan_from is not None and k >= nan_from:
            row = [t] + [math.nan] * (len(row) - 1)
        table.append(row)
    with open(path, "w") as f:
        f.write(",".join(columns) + "\n")
        for row in table:
            f.write(",".join("NaN" if v != v else repr(v) for v in row) + "\n")
    return columns, table


def view(quadfmi_bin, csv: Path, *extra) -> subprocess.CompletedProcess:
    out = csv.with_suffix(".html")
    return subprocess.run([str(quadfmi_bin), "view", str(csv), "-o", str(out), *extra],
                          capture_output=True, text=True, timeout=120)


@pytest.fixture(scope="module")
def browser():
    if not Path(CHROMIUM).is_file():
        pytest.fail(f"no Chromium at {CHROMIUM}: tests/setup.sh installs Debian's chromium")
    profile = tempfile.mkdtemp(prefix="viewer-profile-")
    with sync_playwright() as p:
        context = p.chromium.launch_persistent_context(
            profile, executable_path=CHROMIUM, args=CHROMIUM_ARGS, headless=True, offline=True,
            viewport={"width": 1400, "height": 900})
        yield context
        context.close()
    shutil.rmtree(profile, ignore_errors=True)


class Opened:
    """A page opened from disk, with its console errors and the requests it tried to make
    anywhere but the file itself (all refused)."""

    def __init__(self, context, path: Path):
        self.errors, self.outside = [], []
        self.page = context.new_page()
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        url = path.resolve().as_uri()

        def route(r):
            if r.request.url == url:
                r.continue_()
            else:
                self.outside.append(r.request.url)
                r.abort()

        self.page.route("**/*", route)
        self.page.goto(url)
        self.page.wait_for_function("document.body.dataset.ready === 'true'", timeout=60000)
        self.page.wait_for_timeout(300)

    def readout(self):
        return self.page.evaluate("Object.assign({}, document.getElementById('readout').dataset)")

    def seek_by_slider(self, t: float):
        self.page.evaluate(
            "t => { const s = document.getElementById('time-slider'); s.value = String(t);"
            " s.dispatchEvent(new Event('input', {bubbles: true})); }", t)

    def messages(self):
        return self.page.inner_text("#messages")

    def close(self):
        self.page.close()


def drawn_fraction(png: bytes) -> float:
    """The fraction of pixels unlike the commonest colour: 0 for a blank picture."""
    image = Image.open(io.BytesIO(png)).convert("RGB")
    colours = image.getcolors(maxcolors=1 << 24)
    most = max(count for count, _ in colours)
    return 1 - most / (image.width * image.height)


def assert_draws(opened: Opened, expect_scene=True):
    if expect_scene:
        scene = opened.page.locator("#scene canvas")
        assert scene.count() == 1
        assert drawn_fraction(scene.screenshot()) > 0.01, "the 3D replay is blank"
    plots = opened.page.locator(".plot .u-wrap")
    assert plots.count() >= 1
    for i in range(plots.count()):
        plots.nth(i).scroll_into_view_if_needed()
        assert drawn_fraction(plots.nth(i).screenshot()) > 0.005, f"plot {i} is blank"


def test_a_flight_opens_offline_and_draws_replay_and_plots(tmp_path, quadfmi_bin, browser):
    csv = tmp_path / "flight.csv"
    write_flight(csv, rows=3001, dt=0.01)
    done = view(quadfmi_bin, csv)
    assert done.returncode == 0, done.stderr
    opened = Opened(browser, csv.with_suffix(".html"))
    try:
        assert opened.errors == []
        assert opened.outside == []
        assert opened.page.evaluate("quadfmiViewer.bodies()") == 1
        assert_draws(opened)
        # Position, error, attitude, thrusts and wind each get a plot; a picked variable adds one.
        titles = opened.page.locator(".plot-title").all_inner_texts()
        assert len(titles) == 5, titles
        opened.page.select_option("#variable-picker", "plant.wind[2]")
        opened.page.click("#add-plot")
        assert opened.page.locator(".plot").count() == 6
        assert opened.errors == []
    finally:
        opened.close()


def test_the_read_out_at_a_slider_time_is_the_recorded_row_and_play_advances(tmp_path, quadfmi_bin, browser):
    csv = tmp_path / "flight.csv"
    _, rows = write_flight(csv, rows=3001, dt=0.01)
    assert view(quadfmi_bin, csv).returncode == 0
    opened = Opened(browser, csv.with_suffix(".html"))
    try:
        for k in (0, 1234, 2999, 3000):
            opened.seek_by_slider(rows[k][0])
            shown = opened.readout()
            assert float(shown["rowTime"]) == rows[k][0]
            assert [float(shown[a]) for a in "xyz"] == rows[k][1:4]
        # Between two rows the replay holds the earlier one.
        opened.seek_by_slider(rows[1500][0] + 0.004)
        assert [float(opened.readout()[a]) for a in "xyz"] == rows[1500][1:4]
        # Stepping moves by one recorded row.
        opened.page.click("#step-forward")
        assert [float(opened.readout()[a]) for a in "xyz"] == rows[1501][1:4]
        # A second of page time at 1x moves the replay by about a second.
        opened.seek_by_slider(1.0)
        start = opened.page.evaluate("quadfmiViewer.time()")
        opened.page.click("#play")
        opened.page.wait_for_timeout(1000)
        now = opened.page.evaluate("quadfmiViewer.time()")
        assert 0.5 < now - start < 2.0, (start, now)
        opened.page.select_option("#speed", "10")
        opened.page.wait_for_timeout(500)
        faster = opened.page.evaluate("quadfmiViewer.time()")
        assert faster - now > 2.5, (now, faster)
        assert opened.errors == []
    finally:
        opened.close()


def test_a_fleet_of_64_shows_64_bodies(tmp_path, quadfmi_bin, browser):
    csv = tmp_path / "fleet.csv"
    write_flight(csv, rows=301, dt=0.1, vehicles=[f"plant{i}" for i in range(64)])
    done = view(quadfmi_bin, csv)
    assert done.returncode == 0, done.stderr
    opened = Opened(browser, csv.with_suffix(".html"))
    try:
        assert opened.errors == [] and opened.outside == []
        assert opened.page.evaluate("quadfmiViewer.bodies()") == 64
        assert opened.page.evaluate("quadfmiViewer.bodiesInView()") == 64
        assert opened.page.locator("#vehicle option").count() == 64
        assert_draws(opened)
        # The read-out follows the vehicle picked.
        opened.page.select_option("#vehicle", "37")
        shown = opened.readout()
        assert shown["vehicle"] == "plant37" and float(shown["x"]) == (37 % 8) * 3.0 + 2.0
    finally:
        opened.close()


def test_nan_rows_a_single_row_and_no_position_give_messages(tmp_path, quadfmi_bin, browser):
    cases = {
        "nan": (dict(rows=200, dt=0.01, nan_from=120), "80 of 200 rows hold values that are not finite"),
        "single": (dict(rows=1, dt=0.01), "one row was recorded (t = 0 s)"),
        "no_position": (dict(rows=50, dt=0.01, position=False), "no position columns"),
    }
    for name, (kwargs, expected) in cases.items():
        csv = tmp_path / f"{name}.csv"
        write_flight(csv, **kwargs)
        done = view(quadfmi_bin, csv)
        assert done.returncode == 0, done.stderr
        assert expected in done.stderr, done.stderr
        opened = Opened(browser, csv.with_suffix(".html"))
        try:
            assert expected in opened.messages()
            assert opened.errors == [], (name, opened.errors)
            assert_draws(opened, expect_scene=name != "no_position")
        finally:
            opened.close()
    # The NaN message names the first such row's time and line.
    assert "t = 1.2 s (row 121, line 122" in view(quadfmi_bin, tmp_path / "nan.csv").stderr


def test_view_refuses_a_csv_it_cannot_read_naming_file_and_line(tmp_path, quadfmi_bin):
    bad = tmp_path / "bad.csv"
    bad.write_text("time,plant.x[1]\n0,1\n0.1,oops\n")
    done = view(quadfmi_bin, bad)
    assert done.returncode != 0
    assert f"{bad}:3: 'oops' in column 'plant.x[1]' is not a number" in done.stderr
    assert not bad.with_suffix(".html").exists()
    missing = view(quadfmi_bin, tmp_path / "missing.csv")
    assert missing.returncode != 0 and "missing.csv: cannot read" in missing.stderr


def read_csv(path: Path):
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [[float(v) for v in line.split(",")] for line in f if line.strip()]
    return header, rows


@pytest.fixture(scope="module")
def flown(tmp_path_factory, quadfmi_bin, repo_root, dist):
    """The thesis' SR flight for 3 s through `quadfmi run --view`: the CSV and the page."""
    text = (repo_root / "scenarios" / "geometric_sr.toml").read_text().replace('"../dist/', f'"{dist.as_posix()}/')
    return run_with_view(quadfmi_bin, tmp_path_factory.mktemp("flown") / "sr.toml", text, stop=3)


def run_with_view(quadfmi_bin, system: Path, text: str, stop: float):
    """Writes `text` to `system` and runs it for `stop` seconds with `--view`: the CSV and the page."""
    system.write_text(text)
    csv, page = system.with_suffix(".csv"), system.with_suffix(".html")
    done = subprocess.run([str(quadfmi_bin), "run", str(system), "--stop", str(stop), "-o", str(csv), "--view", str(page), "--quiet"],
                          capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    return csv, page


def test_a_flown_run_shows_its_recorded_position_and_rotors_at_their_limit(flown, browser):
    csv, page = flown
    header, rows = read_csv(csv)
    assert len(rows) == 3001
    x = [header.index(f"plant.x[{i}]") for i in (1, 2, 3)]
    thrust = [header.index(f"plant.rotor_thrust[{i}]") for i in (1, 2, 3, 4)]
    opened = Opened(browser, page)
    try:
        assert opened.errors == [] and opened.outside == []
        vehicle = opened.page.evaluate("JSON.parse(document.getElementById('quadfmi-data').textContent).flights[0].vehicles[0]")
        # The system's plant: the thesis vehicle (plus layout, 0.1857 m arm, 8000 rpm at most),
        # following ref (connected through ctrl).
        assert vehicle["layout"] == "plus" and vehicle["arm"] == 0.1857
        w_max = 8000 * 2 * math.pi / 60
        assert vehicle["thrustRange"][1] == pytest.approx(1.3555e-5 * w_max**2, rel=1e-3)
        assert vehicle["desired"] == [header.index(f"ref.xd[{i}]") for i in (1, 2, 3)]
        assert_draws(opened)
        for k in (0, 777, 2500):
            opened.seek_by_slider(rows[k][0])
            shown = opened.readout()
            assert [float(shown[a]) for a in "xyz"] == [rows[k][c] for c in x]
        # The rotors the page marks at a limit are those recorded at the lowest or highest thrust.
        top = vehicle["thrustRange"][1]
        for k in range(0, 3001, 50):
            at_limit = sum(1 for c in thrust if rows[k][c] >= top * (1 - 1e-6) or rows[k][c] <= 1e-6 * top)
            if at_limit:
                opened.seek_by_slider(rows[k][0])
                assert f"({at_limit} at a limit)" in opened.page.inner_text("#readout")
                break
        else:
            pytest.fail("no recorded row has a rotor at a limit")
    finally:
        opened.close()


def ssv_values(path: Path) -> dict:
    """The parameters of an SSV file by name (values as written, units left aside)."""
    import xml.etree.ElementTree as ET
    ns = {"ssv": "http://ssp-standard.org/SSP1/SystemStructureParameterValues"}
    values = {}
    for p in ET.parse(path).getroot().iterfind("ssv:Parameters/ssv:Parameter", ns):
        (value,) = list(p)
        values[p.get("name")] = float(value.get("value"))
    return values


def test_a_vehicle_given_by_parameter_files_is_drawn_as_they_give_it(tmp_path, quadfmi_bin, repo_root, dist, browser):
    """scenarios/hummingbird_circle.toml gives its plant in vehicles/hummingbird-plant.ssv: the
    page draws that vehicle (its X layout numbered from the front-left rotor, arm and rotor
    limit), not the plant's defaults. With the FMUs gone (the files' units need them),
    `quadfmi view` says so and draws the defaults."""
    scenarios = repo_root / "scenarios"
    text = (scenarios / "hummingbird_circle.toml").read_text()
    text = text.replace('"../dist/', f'"{dist.as_posix()}/').replace('"vehicles/', f'"{scenarios.as_posix()}/vehicles/')
    csv, page = run_with_view(quadfmi_bin, tmp_path / "circle.toml", text, stop=1)
    ssv = ssv_values(scenarios / "vehicles" / "hummingbird-plant.ssv")
    assert ssv["layout"] == 2  # the X numbered from the front-left rotor
    data = "JSON.parse(document.getElementById('quadfmi-data').textContent).flights[0].vehicles[0]"
    opened = Opened(browser, page)
    try:
        assert opened.errors == [] and opened.outside == []
        vehicle = opened.page.evaluate(data)
        assert vehicle["layout"] == "x-front-left" and vehicle["arm"] == ssv["d"]
        # Rotor 1 front-left (x forward, y right), each next a quarter turn clockwise from above.
        drawn = opened.page.evaluate("[0, 1, 2, 3].map(i => QuadReplay.rotorPosition('x-front-left', i, 1))")
        h = math.sqrt(0.5)
        for (x, y, z), (ex, ey) in zip(drawn, [(h, -h), (h, h), (-h, h), (-h, -h)]):
            assert (x, y, z) == (pytest.approx(ex, abs=1e-15), pytest.approx(ey, abs=1e-15), 0)
        assert vehicle["thrustRange"][1] == pytest.approx(ssv["cT"] * ssv["w_max"] ** 2, rel=1e-12)
        assert_draws(opened)
    finally:
        opened.close()
    # The same system without its FMUs: the start tables alone, and a warning that says why.
    (tmp_path / "gone.toml").write_text(text.replace(dist.as_posix(), (tmp_path / "no-such-folder").as_posix()))
    done = view(quadfmi_bin, csv, "--system", str(tmp_path / "gone.toml"))
    assert done.returncode == 0, done.stderr
    assert "FMU not found" in done.stderr and "without the parameter files" in done.stderr
    opened = Opened(browser, csv.with_suffix(".html"))
    try:
        assert opened.page.evaluate(data)["layout"] == "plus"
    finally:
        opened.close()


def test_the_thesis_index_shows_table_5_2_each_runs_replay_the_recovery_runs_and_the_questions(tmp_path, quadfmi_bin, repo_root, dist, browser):
    out = tmp_path / "report"
    done = subprocess.run(
        [str(quadfmi_bin), "thesis", "--duration", "2", "--out", str(out), "--scenarios", str(repo_root / "scenarios"),
         "--dist", str(dist), "--questions", "--quiet"], capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    with open(out / "table52.csv") as f:
        table = [line.strip().split(",") for line in f][1:]
    opened = Opened(browser, out / "index.html")
    try:
        assert opened.errors == [] and opened.outside == []
        cells = opened.page.locator("#table52 tbody tr")
        assert cells.count() == 19
        # The IAES of the first run and its ratio, as table52.csv has them.
        iaes = next(r for r in table if r[1] == "IAES")
        row = cells.nth(9).locator("td").all_inner_texts()
        assert row[0] == "IAES" and float(row[2]) == pytest.approx(float(iaes[3]), abs=1e-4)
        assert float(row[4]) == pytest.approx(float(iaes[5]), abs=0.005)
        options = opened.page.locator("#flight-select option").all_inner_texts()
        # The 8 runs, then the two recovery flips.
        assert len(options) == 10 and "geometric, SR" in options
        assert options[8:] == ["Recovery from roll 178 deg", "Recovery from pitch 178 deg"]
        assert_draws(opened)
        # Each run's replay shows that run's signals (the report's CSV of it).
        opened.page.select_option("#flight-select", label="PID, SR")
        header, rows = read_csv(out / "pid_sr_signals.csv")
        opened.seek_by_slider(rows[150][0])
        shown = opened.readout()
        assert [float(shown[a]) for a in "xyz"] == [rows[150][header.index(c)] for c in ("x", "y", "z")]
        assert_draws(opened)
        # The recovery table: one row per flip and one for the random starts, as the README has it.
        recovery = opened.page.locator("#recovery tbody tr")
        assert recovery.count() == 3
        roll = recovery.nth(0).locator("td").all_inner_texts()
        readme = [[c.strip() for c in line.strip().strip("|").split("|")]
                  for line in (out / "README.md").read_text().splitlines() if line.startswith("|")]
        assert roll in readme and roll[0] == "roll 178 deg", roll
        # Its figure is inline: the SVG text of flip_recovery.svg, drawn.
        figure = opened.page.locator("section.figure svg")
        assert figure.count() == 1
        assert figure.locator("polyline").count() == (out / "flip_recovery.svg").read_text().count("<polyline")
        figure.scroll_into_view_if_needed()
        assert drawn_fraction(figure.screenshot()) > 0.005
        # The open questions' tables, row by row as the README has them: 4 runs x 3 references,
        # 2 geometric runs x 3 desired rates, 3 controllers x 9 noise levels.
        for table_id, count in (("questions-reference", 12), ("questions-desired-rates", 6), ("questions-noise", 27)):
            rows = opened.page.locator(f"#{table_id} tbody tr")
            assert rows.count() == count, table_id
            for i in range(count):
                cells = rows.nth(i).locator("td").all_inner_texts()
                assert cells in readme, (table_id, cells)
        # A flip's replay shows its recorded signals (30 s at the controller's 50 Hz), upside down at
        # the start and upright at the end.
        opened.page.select_option("#flight-select", label="Recovery from roll 178 deg")
        header, rows = read_csv(out / "recovery_roll_178_deg_signals.csv")
        assert len(rows) == 1501 and rows[-1][0] == 30.0
        for k in (0, 97, 750, 1500):
            opened.seek_by_slider(rows[k][0])
            shown = opened.readout()
            assert float(shown["rowTime"]) == rows[k][0]
            assert [float(shown[a]) for a in "xyz"] == [rows[k][header.index(c)] for c in ("x", "y", "z")]
        assert rows[0][header.index("roll")] == pytest.approx(math.radians(178))
        assert rows[-1][header.index("Psi")] < 0.01
        assert_draws(opened)
        assert opened.errors == []
    finally:
        opened.close()


def test_a_study_folder_shows_scatters_histograms_failures_and_a_kept_case(tmp_path, quadfmi_bin, repo_root, dist, browser):
    # Two seeds at two altitudes, 2 s each; the plant refuses the altitude 1000 m (its
    # turbulence model ends at 304.8 m), so half the cases fail, with the plant's message.
    geometric = (repo_root / "scenarios" / "geometric_sr.toml").read_text().replace('"../dist/', f'"{dist.as_posix()}/')
    (tmp_path / "sr.toml").write_text(geometric)
    (tmp_path / "study.toml").write_text(
        'system = ["sr.toml"]\nstop = 2.0\nkeep_series = [0]\n\n[factors]\nplant.seed = { from = 1, to = 2 }\n'
        'plant.altitude = { values = [3.048, 1000.0] }\n\n[metrics]\niaes = { thesis = "IAES" }\n')
    out = tmp_path / "out"
    done = subprocess.run([str(quadfmi_bin), "study", str(tmp_path / "study.toml"), "--quiet", "--workers", "2", "--out", str(out)],
                          capture_output=True, text=True, timeout=600)
    with open(out / "results.csv", newline="") as f:
        results = list(csv.DictReader(f))
    assert sorted(r["status"] for r in results) == ["failed", "failed", "ok", "ok"], (done.stderr, results)
    opened = Opened(browser, out / "index.html")
    try:
        assert opened.errors == [] and opened.outside == []
        assert "4 of 4 cases in this table: 2 ok, 2 failed" in opened.page.inner_text("#counts")
        failed = opened.page.locator("#failed tbody tr").all_inner_texts()
        assert len(failed) == 2 and all("altitude" in row for row in failed), failed
        charts = opened.page.locator(".chart .u-wrap")
        # iaes against plant.seed and plant.altitude, and its histogram.
        assert charts.count() == 3
        for i in range(charts.count()):
            assert drawn_fraction(charts.nth(i).screenshot()) > 0.005, f"chart {i} is blank"
        assert_draws(opened)
        # The kept case is case 0's series, as recorded.
        series_header, rows = read_csv(out / "series" / "case-0.csv")
        opened.seek_by_slider(rows[1000][0])
        shown = opened.readout()
        assert [float(shown[a]) for a in "xyz"] == [rows[1000][series_header.index(f"plant.x[{i}]")] for i in (1, 2, 3)]
    finally:
        opened.close()


def test_a_python_result_views_itself_in_a_file_and_inline(tmp_path, browser):
    import numpy as np

    import quadfmi

    columns, rows = write_flight(tmp_path / "flight.csv", rows=501, dt=0.01)
    result = quadfmi.Result(columns[1:], np.array(rows))
    path = result.view(tmp_path / "result.html", open_browser=False)
    assert path == tmp_path / "result.html"
    opened = Opened(browser, path)
    try:
        assert opened.errors == [] and opened.outside == []
        opened.seek_by_slider(rows[321][0])
        assert [float(opened.readout()[a]) for a in "xyz"] == rows[321][1:4]
        assert_draws(opened)
    finally:
        opened.close()
    # In a notebook: the same page in a sandboxed frame of its own.
    inline = result._repr_html_()
    assert inline.startswith('<iframe srcdoc="') and 'sandbox="allow-scripts"' in inline
    page = browser.new_page()
    errors = []
    page.on("console", lambda m: m.type == "error" and errors.append(m.text))
    try:
        page.set_content(f"<html><body>{inline}</body></html>")
        frame = page.frames[1]
        frame.wait_for_function("document.body.dataset.ready === 'true'", timeout=60000)
        frame.evaluate("quadfmiViewer.seek(%r)" % rows[123][0])
        shown = frame.evaluate("Object.assign({}, document.getElementById('readout').dataset)")
        assert [float(shown[a]) for a in "xyz"] == rows[123][1:4]
        assert errors == []
    finally:
        page.close()
    # What the page says is wrong is also a warning in Python.
    with pytest.warns(UserWarning, match="one row was recorded"):
        quadfmi.Result(columns[1:], np.array(rows[:1])).to_html()
