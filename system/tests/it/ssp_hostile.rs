//! SSP files as a careless or hostile writer makes them: look-alike elements inside vendors'
//! annotations change nothing, values in other units are converted or refused, what SSP 1.0
//! defines is applied (system-level bindings, escaped sources) and what it does not is
//! refused naming the element and its line.

use std::path::{Path, PathBuf};

use crate::ssp::{assert_same, run, ssd, CONNECTIONS};
use crate::util::{fmu, run_system};
use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_system::{SspOptions, System};

/// Every kind of element the reader acts on, as a vendor might write it into an annotation.
const LOOK_ALIKES: &str = r#"
    <ssd:Component name="ghost" source="GHOST"><ssd:Connectors><ssd:Connector name="h" kind="output"><ssc:Real/></ssd:Connector></ssd:Connectors></ssd:Component>
    <ssd:Elements><ssd:Component name="ghost2" source="GHOST"/></ssd:Elements>
    <ssd:Connection startElement="wheel" startConnector="out_spring_damper_f" endElement="chassis" endConnector="velocity"/>
    <ssd:Connections><ssd:Connection startElement="chassis" startConnector="velocity" endElement="wheel" endConnector="out_spring_damper_f"/></ssd:Connections>
    <ssd:ParameterBindings><ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="evil">
      <ssv:Parameters><ssv:Parameter name="mass"><ssv:Real value="1"/></ssv:Parameter></ssv:Parameters>
    </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding></ssd:ParameterBindings>
    <ssv:ParameterSet version="1.0" name="heavy"><ssv:Parameters><ssv:Parameter name="mass"><ssv:Real value="2"/></ssv:Parameter></ssv:Parameters></ssv:ParameterSet>
    <ssc:LinearTransformation factor="1000" offset="5"/>
    <ssc:UnitConversion unit="N"/>
    <osp:StepSizeHint value="0.01"/>
    <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>
    <osp:FixedStepAlgorithm baseStepSize="0.02"/>
    <ssd:DefaultExperiment startTime="1" stopTime="2"/>
    <ssd:Units><ssc:Unit name="m/s"><ssc:BaseUnit m="7"/></ssc:Unit></ssd:Units>
    <ssc:Unit name="N"><ssc:BaseUnit kg="9"/></ssc:Unit>
    <quadfmi:Master algorithm="default" recordInterval="0.01" tolerance="-1"/>
    <ssd:System name="nested"/>
    <ssd:SignalDictionaries/>
    <ssd:ParameterMapping/>
"#;

/// `text` with a vendor's annotation holding [`LOOK_ALIKES`] before each of the closing tags
/// `at` (an `Annotations` element is added where the element has none).
fn with_vendor_annotations(text: &str, at: &[&str]) -> String {
    let annotation = format!(
        r#"<ssd:Annotations><ssc:Annotation type="com.example.vendor">{LOOK_ALIKES}<ssc:Annotation type="org.quadfmi">{LOOK_ALIKES}</ssc:Annotation></ssc:Annotation></ssd:Annotations>"#
    );
    let ghost = fmu("fmi3-reference/BouncingBall.fmu").to_string_lossy().into_owned();
    let mut text = text.to_string();
    for closing in at {
        text = text.replace(closing, &format!("{}{closing}", annotation.replace("GHOST", &ghost)));
    }
    text
}

fn plain_run() -> quadfmi_master::MemoryObserver {
    let (_dir, path) = ssd("1.0", CONNECTIONS);
    run(&path, &SspOptions::default()).expect("plain run")
}

#[test]
fn look_alike_elements_in_a_vendors_annotation_change_nothing() {
    let plain = plain_run();
    // One place at a time, then all at once.
    let places = [
        "</ssd:SystemStructureDescription>",
        "</ssd:System>",
        "</ssd:Component>",
        "</ssd:DefaultExperiment>",
        "</ssd:ParameterBinding>",
    ];
    for at in places.iter().map(|p| vec![*p]).chain([places.to_vec()]) {
        let (_dir, path) = ssd("1.0", CONNECTIONS);
        let text = with_vendor_annotations(&std::fs::read_to_string(&path).expect("read"), &at);
        std::fs::write(&path, text).expect("write");
        let system = System::load_ssp(&path, &SspOptions::default()).unwrap_or_else(|e| panic!("{at:?}: {e}"));
        assert_eq!(system.unit_names(), ["chassis", "wheel"], "{at:?}");
        assert_same(&run(&path, &SspOptions::default()).expect("run"), &plain);
    }
}

#[test]
fn look_alike_elements_inside_the_osp_and_our_annotations_are_read_only_where_they_are_defined() {
    let plain = plain_run();
    let (_dir, path) = ssd("1.0", CONNECTIONS);
    let text = std::fs::read_to_string(&path).expect("read");
    // Inside the OSP annotations (beside the step size hint and the algorithm) and inside ours,
    // everything but a step size hint on a component, the algorithm in the default
    // experiment and quadfmi:Master in the default experiment is ignored.
    let extra = LOOK_ALIKES
        .lines()
        .filter(|l| !l.contains("StepSizeHint") && !l.contains("Algorithm") && !l.contains("quadfmi:Master"))
        .collect::<Vec<_>>()
        .join("\n")
        .replace("GHOST", &fmu("fmi3-reference/BouncingBall.fmu").to_string_lossy());
    let text = text
        .replace(r#"<osp:StepSizeHint value="2e-4"/>"#, &format!(r#"<osp:StepSizeHint value="2e-4"/>{extra}"#))
        .replace(
            r#"<osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="1e-4"/></osp:Algorithm>"#,
            &format!(
                r#"<osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="1e-4"/></osp:Algorithm>{extra}</ssc:Annotation><ssc:Annotation type="org.quadfmi">{extra}<quadfmi:Master>{extra}</quadfmi:Master>"#
            ),
        );
    std::fs::write(&path, &text).expect("write");
    let system = System::load_ssp(&path, &SspOptions::default()).expect("load");
    assert_eq!(system.unit_names(), ["chassis", "wheel"]);
    assert_same(&run(&path, &SspOptions::default()).expect("run"), &plain);
}

#[test]
fn a_vendors_annotation_nested_deep_is_cheap_and_elsewhere_deep_nesting_is_refused() {
    let (_dir, path) = ssd("1.0", CONNECTIONS);
    let text = std::fs::read_to_string(&path).expect("read");
    let deep = |n: usize| format!("{}{}", "<x:E>".repeat(n), "</x:E>".repeat(n));
    let annotated = text.replace(
        "</ssd:System>",
        &format!(
            r#"<ssd:Annotations><ssc:Annotation type="com.example">{}</ssc:Annotation></ssd:Annotations></ssd:System>"#,
            deep(160_000)
        ),
    );
    std::fs::write(&path, annotated).expect("write");
    let started = std::time::Instant::now();
    System::load_ssp(&path, &SspOptions::default()).expect("load");
    // The 160,000 levels are skipped, not built: a reader that built them took 11 s.
    assert!(started.elapsed().as_secs_f64() < 3.0, "{:?}", started.elapsed());
    std::fs::write(&path, text.replace("</ssd:System>", &format!("{}</ssd:System>", deep(1000)))).expect("write");
    let e = System::load_ssp(&path, &SspOptions::default()).err().expect("too deep");
    assert!(e.to_string().contains("nested more than 256 deep"), "{e}");
}

/// An SSD of the FMI 3.0 reference bouncing ball, with `units` in `ssd:Units` and the
/// parameter values `values` (`ssv:Parameter` elements) bound to it; the archive folder.
fn ball(units: &str, values: &str, system_bindings: &str) -> (TempDir, PathBuf) {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    std::fs::copy(fmu("fmi3-reference/BouncingBall.fmu"), dir.path().join("Bouncing Ball.fmu")).expect("copy");
    let text = format!(
        r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription name="ball" version="1.0"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="ball">
    <ssd:Elements>
      <ssd:Component name="ball" source="file:Bouncing%20Ball.fmu">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="set">
                <ssv:Parameters>{values}</ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:ParameterBindings>{system_bindings}</ssd:ParameterBindings>
  </ssd:System>
  <ssd:Units>{units}</ssd:Units>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations><ssc:Annotation type="com.opensimulationplatform">
      <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.01"/></osp:Algorithm>
    </ssc:Annotation></ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
    );
    std::fs::write(dir.path().join("SystemStructure.ssd"), text).expect("write");
    (dir, PathBuf::from("SystemStructure.ssd"))
}

const ACCELERATIONS: &str = r#"<ssc:Unit name="m/s2"><ssc:BaseUnit m="1" s="-2"/></ssc:Unit>
    <ssc:Unit name="cm/s2"><ssc:BaseUnit m="1" s="-2" factor="0.01"/></ssc:Unit>
    <ssc:Unit name="ft/s2"><ssc:BaseUnit m="1" s="-2" factor="0.3048"/></ssc:Unit>
    <ssc:Unit name="N"><ssc:BaseUnit kg="1" m="1" s="-2"/></ssc:Unit>
    <ssc:Unit name="percent"><ssc:BaseUnit factor="0.01"/></ssc:Unit>"#;

fn ball_toml(g: f64, e: f64) -> String {
    format!(
        "[master]\nstop = 1.0\nbase_step = 0.01\nalgorithm = \"jacobi\"\n[instances.ball]\nfmu = \"{}\"\nperiod = 0.01\nstart = {{ g = {g:?}, e = {e:?} }}\n",
        fmu("fmi3-reference/BouncingBall.fmu").display()
    )
}

fn heights(dir: &Path) -> Vec<f64> {
    let system = System::load_ssp(dir, &SspOptions::default()).expect("load");
    let options = quadfmi_system::BuildOptions { ..Default::default() };
    let exec = system.instantiate(&options).expect("build");
    let mut memory = quadfmi_master::MemoryObserver::default();
    let mut observers: [&mut dyn quadfmi_master::Observer; 1] = [&mut memory];
    exec.run(&mut observers).expect("run");
    memory.series("ball.h").expect("h").to_vec()
}

fn toml_heights(g: f64, e: f64) -> Vec<f64> {
    let (memory, _) = run_system(&ball_toml(g, e)).expect("toml run");
    memory.series("ball.h").expect("h").to_vec()
}

#[test]
fn parameter_values_in_another_unit_are_converted_into_the_variables_unit() {
    for (value, unit, g) in
        [("-981", "cm/s2", 0.01 * -981.0), ("-32.2", "ft/s2", 0.3048 * -32.2), ("-9.81", "m/s2", -9.81)]
    {
        let values = format!(r#"<ssv:Parameter name="g"><ssv:Real value="{value}" unit="{unit}"/></ssv:Parameter>"#);
        let (dir, _) = ball(ACCELERATIONS, &values, "");
        assert_eq!(heights(dir.path()), toml_heights(g, 0.7), "{value} {unit}");
    }
}

#[test]
fn parameter_values_that_cannot_be_converted_are_refused_naming_the_line() {
    let cases = [
        // another base unit
        (
            r#"<ssv:Parameter name="g"><ssv:Real value="1" unit="N"/></ssv:Parameter>"#,
            "is given in N (kg.m.s-2), but its variable is in m/s2 (m.s-2)",
        ),
        // a unit the file does not define
        (r#"<ssv:Parameter name="g"><ssv:Real value="1" unit="g0"/></ssv:Parameter>"#, "unit 'g0' is not defined"),
        // a scaled unit on a variable without one
        (
            r#"<ssv:Parameter name="e"><ssv:Real value="70" unit="percent"/></ssv:Parameter>"#,
            "declares no unit to convert into",
        ),
        // the same parameter twice in one set
        (
            r#"<ssv:Parameter name="g"><ssv:Real value="-9"/></ssv:Parameter>
                  <ssv:Parameter name="g"><ssv:Real value="-10"/></ssv:Parameter>"#,
            "a second value for parameter 'g' in parameter set 'set'",
        ),
    ];
    for (values, expected) in cases {
        let (dir, _) = ball(ACCELERATIONS, values, "");
        let e = System::load_ssp(dir.path(), &SspOptions::default()).err().expect("refused");
        assert!(e.to_string().contains(expected), "{e}");
        assert!(e.to_string().contains("SystemStructure.ssd"), "{e}");
        assert!(e.line().is_some_and(|l| l >= 12), "{e}");
    }
}

#[test]
fn a_system_level_binding_with_dot_notation_sets_the_component_and_wins() {
    let system = r#"<ssd:ParameterBinding><ssd:ParameterValues><ssv:ParameterSet version="1.0" name="outer">
      <ssv:Parameters><ssv:Parameter name="ball.e"><ssv:Real value="0.6"/></ssv:Parameter>
      <ssv:Parameter name="ball.g"><ssv:Real value="-1000" unit="cm/s2"/></ssv:Parameter></ssv:Parameters>
    </ssv:ParameterSet></ssd:ParameterValues></ssd:ParameterBinding>"#;
    let inner = r#"<ssv:Parameter name="e"><ssv:Real value="0.9"/></ssv:Parameter>"#;
    let (dir, _) = ball(ACCELERATIONS, inner, system);
    assert_eq!(heights(dir.path()), toml_heights(0.01 * -1000.0, 0.6));
    // A prefix carries the component too; a name without one, or of no component, is refused.
    let prefixed = system
        .replace("<ssd:ParameterBinding>", r#"<ssd:ParameterBinding prefix="ball.">"#)
        .replace("ball.e", "e")
        .replace("ball.g", "g");
    let (dir, _) = ball(ACCELERATIONS, inner, &prefixed);
    assert_eq!(heights(dir.path()), toml_heights(0.01 * -1000.0, 0.6));
    for (bad, expected) in [("ball.e", "e"), ("ball.e", "cart.e")] {
        let (dir, _) = ball(ACCELERATIONS, inner, &system.replace(bad, expected));
        let e = System::load_ssp(dir.path(), &SspOptions::default()).err().expect("refused");
        let message = if expected == "e" { "names no component" } else { "the system has no component 'cart'" };
        assert!(e.to_string().contains(message), "{e}");
    }
}

#[test]
fn an_escaped_source_loads_and_a_missing_ssp_is_named_as_one() {
    // The component's source is "file:Bouncing%20Ball.fmu".
    let (dir, _) = ball(ACCELERATIONS, "", "");
    assert_eq!(heights(dir.path()), toml_heights(-9.81, 0.7));
    let e = System::load_ssp(&dir.path().join("missing.ssp"), &SspOptions::default()).err().expect("missing");
    assert!(e.to_string().starts_with("SSP not found"), "{e}");
}

#[test]
fn a_second_transformation_a_nul_byte_and_a_negative_tolerance_are_refused() {
    let both = r#"<ssd:Connection startElement="chassis" startConnector="velocity" endElement="wheel" endConnector="in_vel">
        <ssc:LinearTransformation factor="2"/><ssc:UnitConversion/></ssd:Connection>
      <ssd:Connection startElement="wheel" startConnector="out_spring_damper_f" endElement="chassis" endConnector="force"/>"#;
    let (_dir, path) = ssd("1.0", both);
    let e = System::load_ssp(&path, &SspOptions::default()).err().expect("refused");
    assert!(
        e.to_string()
            .contains("<UnitConversion>: connection chassis.velocity -> wheel.in_vel: a second transformation"),
        "{e}"
    );
    let (_dir, path) = ssd("1.0", &CONNECTIONS.replacen("/>", "/>\u{0}", 1));
    let e = System::load_ssp(&path, &SspOptions::default()).err().expect("refused");
    assert!(e.to_string().contains("a NUL byte"), "{e}");
    assert!(e.line().is_some(), "{e}");
    for tolerance in ["-1", "0", "NaN"] {
        let (_dir, path) = ssd("1.0", CONNECTIONS);
        let text = std::fs::read_to_string(&path).expect("read").replace(
            "</ssd:Annotations>\n  </ssd:DefaultExperiment>",
            &format!(r#"<ssc:Annotation type="org.quadfmi"><quadfmi:Master tolerance="{tolerance}"/></ssc:Annotation></ssd:Annotations></ssd:DefaultExperiment>"#),
        );
        std::fs::write(&path, text).expect("write");
        let e = System::load_ssp(&path, &SspOptions::default()).err().expect("refused");
        assert!(e.to_string().contains("tolerance"), "{tolerance}: {e}");
    }
}
