//! Bad study files are refused with the file and the line of the culprit.

mod common;

use common::{shared_fmu, Scratch};
use quadfmi_study::Study;

fn error(body: &str) -> String {
    let dir = Scratch::new(&format!("bad-{:x}", body.len() * 31 + body.bytes().map(|b| b as usize).sum::<usize>()));
    let fmu = shared_fmu("fmi3-reference/Dahlquist.fmu");
    dir.write(
        "system.toml",
        &format!("[master]\nstop = 1.0\n[instances.a]\nfmu = \"{}\"\nperiod = 0.1\n", fmu.display()),
    );
    let path = dir.write("study.toml", &format!("system = \"system.toml\"\n{body}"));
    match Study::load(&path) {
        Ok(_) => panic!("accepted:\n{body}"),
        Err(e) => e.to_string().replace(&dir.0.display().to_string(), "DIR"),
    }
}

#[test]
fn each_error_names_file_and_line() {
    let cases = [
        ("[factors]\na.k = [1.0]\na.q = [1.0, 2.0]\n", "DIR/study.toml:4: factor 'a.q': unknown variable 'q'"),
        ("[factors]\n\"a.x\" = { uniform = [0.0, 1.0] }\n", "DIR/study.toml:3: factor 'a.x': 'a.x' is a continuous output: a factor sets a value, so it must be a parameter or an input"),
        ("[factors]\na.k = []\n", "DIR/study.toml:3: factor 'a.k': has no values"),
        ("[factors]\na.k = { linspace = [0.0, 1.0, 0] }\n", "DIR/study.toml:3: factor 'a.k': linspace needs finite ends and a count >= 1"),
        ("\n[factors]\na.k = { from = 5, to = 4 }\n", "DIR/study.toml:4: factor 'a.k': the range from 5 to 4 is empty"),
        ("[factors]\na.k = { normal = [1.0, -0.5] }\n", "DIR/study.toml:3: factor 'a.k': normal needs a standard deviation > 0, not -0.5"),
        ("[factors]\na.k = { uniform = [2.0, 1.0] }\n", "DIR/study.toml:3: factor 'a.k': uniform needs low < high"),
        ("[factors]\na.k = { lognormal = [0.0] }\n", "DIR/study.toml:3: factor 'a.k': lognormal is [mu, sigma of the logarithm]"),
        // An unknown distribution reads as a variable `k.gamma` (TOML's dotted keys).
        ("[factors]\na.k = { gamma = [1.0, 2.0] }\n", "DIR/study.toml:3: factor 'a.k.gamma': unknown variable 'k.gamma'"),
        ("[factors]\na.k = { uniform = [1.0, 2.0], gamma = [1.0] }\n", "DIR/study.toml:3: a factor's table takes only"),
        ("[metrics]\nz = { final = \"a.y\" }\n", "DIR/study.toml:3: metric 'z': unknown variable 'y'"),
        ("[metrics]\nz = { final = \"a.x\", min = \"a.x\" }\n", "DIR/study.toml:3: metric 'z': give exactly one of"),
        ("[metrics]\nz = { thesis = \"IAE w\" }\n", "DIR/study.toml:3: metric 'z': 'IAE w' is not an index of Table 5.2"),
        ("[factors]\na.k = [1.0]\nm = { values = [1.0], scales = { \"a.k\" = 2.0 } }\n", "DIR/study.toml:4: factor 'm' sets 'a.k', which factor 'a.k' sets too"),
        ("samples = 0\n", "DIR/study.toml:2: samples 0 must be >= 1"),
        ("sed = 1\n", "DIR/study.toml:2: unknown field `sed`"),
        // The stop time replaces the system's: its errors name the study's line.
        ("stop = 0.05\n", "DIR/study.toml:2: stop 0.05: the span from start 0 to stop 0.05 is not a multiple of the base step 0.1 (system DIR/system.toml)"),
        // Studies larger than what can be held are refused, naming the limit.
        ("[factors]\na.k = { linspace = [0.5, 1.0, 1000000000] }\n", "DIR/study.toml:3: factor 'a.k': a grid of 1000000000 levels, more than the limit of 100000000"),
        ("[factors]\na.k = { from = -9223372036854775808, to = 9223372036854775807 }\n", "DIR/study.toml:3: factor 'a.k': a grid of 18446744073709551616 levels, more than the limit of 100000000"),
        ("samples = 1000000000000\n[factors]\na.k = { uniform = [0.5, 1.0] }\n", "DIR/study.toml: the study has 1000000000000 cases (1000000000000 samples), more than the limit of 1000000000"),
        ("samples = 4611686018427387904\n[factors]\na.k = [1.0, 2.0, 3.0, 4.0]\n", "DIR/study.toml: the study has over 2^64 cases (4 x 4611686018427387904 samples), more than the limit of 1000000000"),
        ("samples = 4000000000\nlatin_hypercube = true\n[factors]\na.k = { uniform = [0.5, 1.0] }\n", "DIR/study.toml: the study has 4000000000 cases (4000000000 samples), more than the limit of 1000000000"),
        ("samples = 200000000\nlatin_hypercube = true\n[factors]\na.k = { uniform = [0.5, 1.0] }\n", "DIR/study.toml: a Latin hypercube of 200000000 samples of 1 random factor holds 200000000 strata, more than the limit of 100000000"),
    ];
    for (body, expected) in cases {
        let e = error(body);
        assert!(e.starts_with(expected), "for\n{body}got:      {e}\nexpected: {expected}");
    }
}

#[test]
fn an_unknown_system_names_the_line_of_system() {
    let dir = Scratch::new("bad-system");
    let path = dir.write("study.toml", "seed = 1\nsystem = \"missing.toml\"\n");
    let e = Study::load(&path).err().expect("refused").to_string();
    assert!(e.starts_with(&format!("{}:2: system {}", path.display(), dir.0.join("missing.toml").display())), "{e}");
}
