//! SSP system structure files are read into the same description as TOML files: a hand-written
//! SSD runs exactly like the equivalent TOML system, and every error names the file, the element
//! and the line.

use std::path::{Path, PathBuf};

use crate::util::{fmu, run_system};
use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_master::{MemoryObserver, Observer};
use quadfmi_system::{BuildOptions, SspOptions, System};

/// The quarter truck as an SSD (version `VERSION`), FMU sources absolute; the `osp:` prefix is
/// used without being declared, as OSP files do.
const TRUCK: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription name="truck" version="VERSION"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="truck">
    <ssd:Elements>
      <ssd:Component name="chassis" source="CHASSIS">
        <ssd:Connectors>
          <ssd:Connector name="velocity" kind="output"><ssc:Real unit="m/s"/></ssd:Connector>
          <ssd:Connector name="force" kind="input"><ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="heavy">
                <ssv:Parameters>
                  <ssv:Parameter name="mass"><ssv:Real value="400"/></ssv:Parameter>
                  <ssv:Parameter name="solverType"><ssv:String value="Euler"/></ssv:Parameter>
                  <ssv:Parameter name="timeStep"><ssv:Real value="1e-5"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="light">
                <ssv:Parameters>
                  <ssv:Parameter name="mass"><ssv:Real value="300"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="wheel" source="WHEEL">
        <ssd:Connectors>
          <ssd:Connector name="in_vel" kind="input"><ssc:Real unit="m/s"/></ssd:Connector>
          <ssd:Connector name="out_spring_damper_f" kind="output"><ssc:Real unit="N"/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding source="wheel.ssv"/>
          <ssd:ParameterBinding prefix="solver">
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="heavy">
                <ssv:Parameters>
                  <ssv:Parameter name="Type"><ssv:String value="Euler"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
        <ssd:Annotations>
          <ssc:Annotation type="com.opensimulationplatform">
            <osp:StepSizeHint value="2e-4"/>
          </ssc:Annotation>
        </ssd:Annotations>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      CONNECTIONS
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="0.05">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="1e-4"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#;

pub(crate) const CONNECTIONS: &str = r#"<ssd:Connection startElement="chassis" startConnector="velocity" endElement="wheel" endConnector="in_vel"/>
      <ssd:Connection startElement="wheel" startConnector="out_spring_damper_f" endElement="chassis" endConnector="force"/>"#;

const WHEEL_SSV: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="heavy" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
    <ssv:Parameter name="mass"><ssv:Real value="40"/></ssv:Parameter>
    <ssv:Parameter name="timeStep"><ssv:Real value="1e-5"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;

/// The same system in TOML, with the chassis mass given.
fn truck_toml(chassis_mass: f64) -> String {
    crate::util::quarter_truck("", &format!("mass = {chassis_mass:?}, solverType = \"Euler\", timeStep = 1e-5"))
}

/// A folder with `system.ssd` (from [`TRUCK`] with `version` and `connections`) and `wheel.ssv`.
pub(crate) fn ssd(version: &str, connections: &str) -> (TempDir, PathBuf) {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    let text = TRUCK
        .replace("VERSION", version)
        .replace("CONNECTIONS", connections)
        .replace("CHASSIS", &fmu("fmi2-quarter-truck/Chassis.fmu").to_string_lossy())
        .replace("WHEEL", &fmu("fmi2-quarter-truck/Wheel.fmu").to_string_lossy());
    let path = dir.path().join("system.ssd");
    std::fs::write(&path, text).expect("write ssd");
    std::fs::write(dir.path().join("wheel.ssv"), WHEEL_SSV).expect("write ssv");
    (dir, path)
}

pub(crate) fn run(path: &Path, options: &SspOptions) -> quadfmi_fmi_import::Result<MemoryObserver> {
    let system = System::load_ssp(path, options)?;
    let exec = system.instantiate(&BuildOptions::default())?;
    let mut memory = MemoryObserver::default();
    let mut observers: [&mut dyn Observer; 1] = [&mut memory];
    exec.run(&mut observers)?;
    Ok(memory)
}

pub(crate) fn assert_same(ssp: &MemoryObserver, toml: &MemoryObserver) {
    for column in ["chassis.velocity", "chassis.position", "wheel.out_spring_damper_f", "wheel.position"] {
        let (a, b) = (ssp.series(column).expect(column), toml.series(column).expect(column));
        assert_eq!(a.len(), 501, "{column}");
        assert_eq!(a, b, "{column}");
    }
}

#[test]
fn an_ssd_runs_like_the_same_system_in_toml() {
    let (_dir, path) = ssd("1.0", CONNECTIONS);
    let (toml, _) = run_system(&truck_toml(400.0)).expect("toml run");
    // Every parameter set applies, in file order: the chassis ends with the "light" mass.
    let (light, _) = run_system(&truck_toml(300.0)).expect("toml run");
    assert_same(&run(&path, &SspOptions::default()).expect("ssp run"), &light);
    let heavy = SspOptions { parameter_set: Some("heavy".into()), ..SspOptions::default() };
    assert_same(&run(&path, &heavy).expect("ssp run"), &toml);
    // System::load reads an .ssd too.
    assert!(System::load(&path).is_ok());
}

#[test]
fn ssp_2_0_roots_are_read_and_other_versions_refused() {
    let (_dir, path) = ssd("2.0", CONNECTIONS);
    System::load_ssp(&path, &SspOptions::default()).expect("SSP 2.0");
    let (_dir, path) = ssd("3.0", CONNECTIONS);
    let e = System::load_ssp(&path, &SspOptions::default()).err().expect("refused");
    assert!(e.to_string().contains("<SystemStructureDescription>: version \"3.0\""), "{e}");
    assert_eq!(e.line(), Some(2));
}

fn error(connections: &str) -> quadfmi_fmi_import::Error {
    let (_dir, path) = ssd("1.0", connections);
    System::load_ssp(&path, &SspOptions::default()).err().expect("the SSD should be refused")
}

/// The line of the first line of `connections` in the SSD.
const CONNECTION_LINE: usize = 61;

#[test]
fn a_builder_error_names_the_element_and_line() {
    let e = error(
        r#"<ssd:Connection startElement="chassis" startConnector="speed" endElement="wheel" endConnector="in_vel"/>"#,
    );
    let text = e.to_string();
    assert!(text.contains(&format!("system.ssd:{CONNECTION_LINE}:")), "{text}");
    assert!(text.contains("<ssd:Connection chassis.speed -> wheel.in_vel>: unknown variable 'speed'"), "{text}");
}

#[test]
fn unit_mismatches_without_a_conversion_and_mapping_transformations_are_refused() {
    let e = error(
        r#"<ssd:Connection startElement="wheel" startConnector="out_spring_damper_f" endElement="wheel" endConnector="in_vel"/>"#,
    );
    assert!(e.to_string().contains("<Connection>: unit mismatch: 'wheel.out_spring_damper_f' is in N"), "{e}");
    assert_eq!(e.line(), Some(CONNECTION_LINE));
    let e = error(
        r#"<ssd:Connection startElement="chassis" startConnector="velocity" endElement="wheel" endConnector="in_vel">
        <ssc:BooleanMappingTransformation/></ssd:Connection>"#,
    );
    let text = e.to_string();
    assert!(text.contains("<BooleanMappingTransformation>: connection chassis.velocity -> wheel.in_vel"), "{text}");
    assert!(text.contains("mapping transformations are not supported"), "{text}");
    assert_eq!(e.line(), Some(CONNECTION_LINE + 1));
}

/// The truck of [`TRUCK`] with `connections`, `units` (the content of `ssd:Units`), the
/// velocity recorded at both ends of its connection, and the wheel stepping with the chassis
/// (so that the recorded input is always the one of the recorded output).
fn transformed_truck(connections: &str, units: &str) -> (TempDir, PathBuf) {
    let (dir, path) = ssd("1.0", connections);
    let text = std::fs::read_to_string(&path).expect("read ssd").replacen(r#"value="2e-4""#, r#"value="1e-4""#, 1);
    let recorded = format!(
        r#"</ssc:Annotation>
      <ssc:Annotation type="{}">
        <quadfmi:Master><quadfmi:Record><quadfmi:Variable name="chassis.velocity"/><quadfmi:Variable name="wheel.in_vel"/></quadfmi:Record></quadfmi:Master>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
  <ssd:Units>{units}</ssd:Units>"#,
        quadfmi_system::ssp::QUADFMI_ANNOTATION
    );
    let text = text.replacen("</ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>", &recorded, 1);
    assert!(text.contains("<ssd:Units>"), "the template changed");
    std::fs::write(&path, text).expect("write ssd");
    (dir, path)
}

/// Runs `path`; the velocity recorded at the chassis and at the wheel, which must differ.
fn velocity_at_both_ends(path: &Path) -> (Vec<f64>, Vec<f64>) {
    let memory = run(path, &SspOptions::default()).expect("run");
    let (out, inp) = (memory.series("chassis.velocity").expect("out"), memory.series("wheel.in_vel").expect("in"));
    assert_eq!(out.len(), 501);
    assert!(out.iter().any(|v| *v != 0.0), "the velocity stays 0");
    (out, inp)
}

#[test]
fn a_linear_transformation_scales_and_offsets_the_input() {
    let connections = CONNECTIONS.replacen(
        r#"endConnector="in_vel"/>"#,
        r#"endConnector="in_vel"><ssc:LinearTransformation factor="2" offset="0.5"/></ssd:Connection>"#,
        1,
    );
    let (_dir, path) = transformed_truck(&connections, "");
    let (out, inp) = velocity_at_both_ends(&path);
    // Row 0 is recorded after initialisation, when the input has been set from the output too.
    for (row, (o, i)) in out.iter().zip(&inp).enumerate() {
        assert_eq!(i.to_bits(), (2.0 * o + 0.5).to_bits(), "row {row}: {i} is not 2 * {o} + 0.5");
    }
    // The transformed wheel drives the chassis differently from the plain system.
    let (_dir, plain) = transformed_truck(CONNECTIONS, "");
    assert_ne!(velocity_at_both_ends(&plain).0, out);
}

const SPEED_UNITS: &str = r#"<ssc:Unit name="km/h"><ssc:BaseUnit m="1" s="-1" factor="0.2777777777777778"/></ssc:Unit>
    <ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>
    <ssc:Unit name="N"><ssc:BaseUnit kg="1" m="1" s="-2"/></ssc:Unit>"#;

#[test]
fn a_unit_conversion_converts_between_the_units_of_the_connectors() {
    let connections = CONNECTIONS
        .replacen(
            r#"endConnector="in_vel"/>"#,
            r#"endConnector="in_vel"><ssc:UnitConversion unit="m/s"/></ssd:Connection>"#,
            1,
        )
        .to_string();
    let (_dir, path) = transformed_truck(&connections, SPEED_UNITS);
    // The chassis' velocity is declared in km/h: the wheel receives it in m/s.
    let text = std::fs::read_to_string(&path).expect("read").replacen(
        r#"<ssd:Connector name="velocity" kind="output"><ssc:Real unit="m/s"/>"#,
        r#"<ssd:Connector name="velocity" kind="output"><ssc:Real unit="km/h"/>"#,
        1,
    );
    std::fs::write(&path, text).expect("write");
    let (out, inp) = velocity_at_both_ends(&path);
    // value_SI = factor * value + offset on both sides, solved for the input.
    let (factor, offset) = (0.2777777777777778 / 1.0, (0.0 - 0.0) / 1.0);
    for (row, (o, i)) in out.iter().zip(&inp).enumerate() {
        assert_eq!(i.to_bits(), (factor * o + offset).to_bits(), "row {row}: {i} is not {o} km/h in m/s");
    }
}

#[test]
fn unit_conversions_between_other_base_units_and_undefined_units_are_refused() {
    let convert = CONNECTIONS.replacen(
        r#"endConnector="in_vel"/>"#,
        r#"endConnector="in_vel"><ssc:UnitConversion unit="m/s"/></ssd:Connection>"#,
        1,
    );
    let load = |units: &str| {
        let (_dir, path) = transformed_truck(&convert, units);
        let text = std::fs::read_to_string(&path).expect("read").replacen(
            r#"<ssc:Real unit="m/s"/>"#,
            r#"<ssc:Real unit="N"/>"#,
            1,
        );
        std::fs::write(&path, text).expect("write");
        System::load_ssp(&path, &SspOptions::default()).err().expect("the conversion should be refused")
    };
    let e = load(SPEED_UNITS);
    let text = e.to_string();
    assert!(text.contains("<UnitConversion>: connection chassis.velocity -> wheel.in_vel: unit conversion"), "{text}");
    assert!(text.contains("'N' and 'm/s' have different base units (kg.m.s-2 and m.s-1)"), "{text}");
    assert_eq!(e.line(), Some(CONNECTION_LINE));
    let e = load(r#"<ssc:Unit name="m/s"><ssc:BaseUnit m="1" s="-1"/></ssc:Unit>"#);
    assert!(e.to_string().contains("unit 'N' is not defined in <ssd:Units>"), "{e}");
}

/// An FMU holding only `xml` as its modelDescription.xml (enough to load and validate it).
fn described(dir: &Path, name: &str, xml: &str) -> PathBuf {
    use std::io::Write;
    let path = dir.join(format!("{name}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).expect("create"));
    zip.start_file("modelDescription.xml", zip::write::SimpleFileOptions::default()).expect("entry");
    zip.write_all(xml.as_bytes()).expect("write");
    zip.finish().expect("finish");
    path
}

#[test]
fn a_transformation_of_an_integer_connection_is_refused() {
    let dir = TempDir::new("quadfmi-it").expect("temp dir");
    described(
        dir.path(),
        "counter",
        r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g"><CoSimulation modelIdentifier="m"/>
        <ModelVariables>
        <ScalarVariable name="n" valueReference="1" causality="output" variability="discrete"><Integer/></ScalarVariable>
        <ScalarVariable name="m" valueReference="2" causality="input" variability="discrete"><Integer start="0"/></ScalarVariable>
        </ModelVariables></fmiModelDescription>"#,
    );
    let ssd = |transformation: &str| {
        format!(
            r#"<ssd:SystemStructureDescription name="s" version="1.0"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="a" source="counter.fmu"/>
      <ssd:Component name="b" source="counter.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="n" endElement="b" endConnector="m">{transformation}</ssd:Connection>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1">
    <ssd:Annotations>
      <ssc:Annotation type="com.opensimulationplatform">
        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize="0.1"/></osp:Algorithm>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
"#
        )
    };
    let path = dir.path().join("system.ssd");
    // The identity is no transformation.
    std::fs::write(&path, ssd(r#"<ssc:LinearTransformation factor="1" offset="0"/>"#)).expect("write");
    System::load_ssp(&path, &SspOptions::default()).expect("identity on an Integer connection");
    std::fs::write(&path, ssd(r#"<ssc:LinearTransformation factor="2"/>"#)).expect("write");
    let e = System::load_ssp(&path, &SspOptions::default()).err().expect("refused");
    let text = e.to_string();
    assert!(text.contains("<ssd:Connection a.n -> b.m>: connection 'a.n' -> 'b.m': factor 2 and offset 0"), "{text}");
    assert!(text.contains("apply to Real (Float64) variables only, but 'n' is Int32"), "{text}");
    assert_eq!(e.line(), Some(10));
}

#[test]
fn an_ssd_without_a_stop_time_runs_with_one_given() {
    let (_dir, path) = ssd("1.0", CONNECTIONS);
    let text = std::fs::read_to_string(&path).expect("read").replacen(r#" stopTime="0.05""#, "", 1);
    std::fs::write(&path, text).expect("write");
    let system = System::load_ssp(&path, &SspOptions::default()).expect("loads without a stop time");
    let e = system.instantiate(&BuildOptions::default()).err().expect("no stop time");
    assert!(e.to_string().contains("no stopTime in <ssd:DefaultExperiment>"), "{e}");
    assert!(e.to_string().contains("--stop"), "{e}");
    let exec = system.instantiate(&BuildOptions { stop: Some(0.02), ..BuildOptions::default() }).expect("build");
    let mut memory = MemoryObserver::default();
    let mut observers: [&mut dyn Observer; 1] = [&mut memory];
    exec.run(&mut observers).expect("run");
    assert_eq!(memory.series("chassis.velocity").expect("column").len(), 201);
    // The same for a TOML file without `stop`.
    let file = crate::util::system_file(&truck_toml(400.0).replacen("stop = 0.05\n", "", 1));
    let system = System::load(&file.path).expect("loads without a stop time");
    let e = system.instantiate(&BuildOptions::default()).err().expect("no stop time");
    assert!(e.to_string().contains("[master] needs a stop time (stop = ..., or --stop)"), "{e}");
    system.instantiate(&BuildOptions { stop: Some(0.02), ..BuildOptions::default() }).expect("build");
}

#[test]
fn malformed_xml_and_nested_systems_name_the_line() {
    let e = error("<ssd:Connection startElement=\"chassis\"\n>");
    assert!(e.to_string().contains("malformed XML"), "{e}");
    assert!(e.line().is_some_and(|l| l >= CONNECTION_LINE), "{e}");
    // A system among the elements; elsewhere (in the connections, say) it is not read at all.
    let (_dir, path) = ssd("1.0", CONNECTIONS);
    let text = std::fs::read_to_string(&path).expect("read ssd");
    let line = text[..text.find("</ssd:Elements>").expect("elements")].lines().count();
    std::fs::write(&path, text.replacen("</ssd:Elements>", "<ssd:System name=\"inner\"/></ssd:Elements>", 1))
        .expect("write");
    let e = System::load_ssp(&path, &SspOptions::default()).err().expect("refused");
    assert!(e.to_string().contains("<System>: nested systems are not supported"), "{e}");
    assert_eq!(e.line(), Some(line));
}

#[test]
fn unknown_parameter_sets_and_ssds_are_named() {
    let (_dir, path) = ssd("1.0", CONNECTIONS);
    let options = SspOptions { parameter_set: Some("medium".into()), ..SspOptions::default() };
    let e = System::load_ssp(&path, &options).err().expect("refused");
    assert!(e.to_string().contains("no parameter set named 'medium'; there are: 'heavy', 'light'"), "{e}");
    let options = SspOptions { ssd: Some("Other".into()), ..SspOptions::default() };
    let e = System::load_ssp(path.parent().unwrap(), &options).err().expect("refused");
    assert!(e.to_string().contains("no SSD 'Other.ssd' here; there are: 'system.ssd'"), "{e}");
    // A folder with one SSD, not named SystemStructure.ssd, is read.
    System::load_ssp(path.parent().unwrap(), &SspOptions::default()).expect("folder");
}
