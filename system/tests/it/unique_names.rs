//! The FMI standard requires unique variable names (and in FMI 3.0 unique value references):
//! a description breaking that is refused, naming the file, the name and both value references
//! (and for FMI 2.0 both `ScalarVariable` indices); FMI 2.0 aliases (one value reference,
//! several names) stay allowed.

use std::io::Write;
use std::path::PathBuf;

use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_fmi_import::{ErrorKind, Fmu};

/// An FMU holding only `xml` as its modelDescription.xml (enough to load and describe it).
fn described(dir: &TempDir, name: &str, xml: &str) -> PathBuf {
    let path = dir.path().join(format!("{name}.fmu"));
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).expect("create"));
    zip.start_file("modelDescription.xml", zip::write::SimpleFileOptions::default()).expect("entry");
    zip.write_all(xml.as_bytes()).expect("write");
    zip.finish().expect("finish");
    path
}

fn fmi2(variables: &str) -> String {
    format!(
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"M\" guid=\"g\"><CoSimulation modelIdentifier=\"m\"/>\
         <ModelVariables>{variables}</ModelVariables></fmiModelDescription>"
    )
}

fn fmi3(variables: &str) -> String {
    format!(
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"M\" instantiationToken=\"t\"><CoSimulation modelIdentifier=\"m\"/>\
         <ModelVariables>{variables}</ModelVariables></fmiModelDescription>"
    )
}

fn load_error(name: &str, xml: &str) -> String {
    let dir = TempDir::new("unique-names").expect("dir");
    let path = described(&dir, name, xml);
    let e = Fmu::load(&path).expect_err("a duplicate must be refused");
    assert_eq!(e.kind(), ErrorKind::ModelDescription, "{e}");
    let text = e.to_string();
    assert!(text.contains(&format!("{name}.fmu: modelDescription.xml")), "{text}");
    text
}

#[test]
fn fmi2_duplicate_names_are_refused_with_both_indices_and_value_references() {
    let text = load_error(
        "TwoY",
        &fmi2(
            "<ScalarVariable name=\"u\" valueReference=\"0\" causality=\"input\"><Real start=\"0\"/></ScalarVariable>\
             <ScalarVariable name=\"y\" valueReference=\"7\" causality=\"output\"><Real/></ScalarVariable>\
             <ScalarVariable name=\"y\" valueReference=\"9\" causality=\"output\"><Integer/></ScalarVariable>",
        ),
    );
    assert!(
        text.contains("two variables are named 'y', ScalarVariable 2 (value reference 7) and ScalarVariable 3 (value reference 9)"),
        "{text}"
    );
}

#[test]
fn fmi3_duplicate_names_and_value_references_are_refused() {
    let text = load_error(
        "TwoNames",
        &fmi3("<Float64 name=\"y\" valueReference=\"1\" causality=\"output\"/><Int32 name=\"y\" valueReference=\"2\" causality=\"output\"/>"),
    );
    assert!(text.contains("two variables are named 'y', value reference 1 and value reference 2"), "{text}");
    let text = load_error(
        "TwoRefs",
        &fmi3("<Float64 name=\"a\" valueReference=\"4\" causality=\"output\"/><Float64 name=\"b\" valueReference=\"4\" causality=\"output\"/>"),
    );
    assert!(text.contains("variables 'a' (Float64) and 'b' (Float64) share value reference 4"), "{text}");
    // Of different types too: FMI 3.0 value references are unique across the FMU.
    let text = load_error(
        "TwoTypes",
        &fmi3("<Float64 name=\"a\" valueReference=\"4\" causality=\"output\"/><Int32 name=\"b\" valueReference=\"4\" causality=\"output\"/>"),
    );
    assert!(text.contains("variables 'a' (Float64) and 'b' (Int32) share value reference 4"), "{text}");
}

#[test]
fn fmi2_aliases_and_value_references_shared_across_types_are_kept() {
    let dir = TempDir::new("unique-names").expect("dir");
    let xml = fmi2(
        "<ScalarVariable name=\"x\" valueReference=\"3\" causality=\"output\"><Real/></ScalarVariable>\
         <ScalarVariable name=\"x_alias\" valueReference=\"3\" causality=\"local\"><Real/></ScalarVariable>\
         <ScalarVariable name=\"n\" valueReference=\"3\" causality=\"parameter\" variability=\"fixed\"><Integer start=\"2\"/></ScalarVariable>",
    );
    let fmu = Fmu::load(&described(&dir, "Aliases", &xml)).expect("aliases are valid FMI 2.0");
    let md = fmu.description();
    let found: Vec<(usize, u32)> =
        ["x", "x_alias", "n"].iter().map(|n| md.variable(n).map(|(i, v)| (i, v.vr)).expect(n)).collect();
    assert_eq!(found, [(0, 3), (1, 3), (2, 3)]);
}

/// An FMI 3.0 ModelStructure of 10^5 outputs, each depending on the one input, is resolved
/// (by value reference) to the right variables.
#[test]
fn a_wide_fmi3_model_structure_resolves_every_output() {
    const N: u32 = 100_000;
    let mut vars = String::from("<Float64 name=\"u\" valueReference=\"0\" causality=\"input\" start=\"0\"/>");
    let mut structure = String::new();
    // Value references in reverse document order, so that resolving by position would fail.
    for i in 1..=N {
        vars.push_str(&format!("<Float64 name=\"y{i}\" valueReference=\"{}\" causality=\"output\"/>", N + 1 - i));
        structure.push_str(&format!("<Output valueReference=\"{i}\" dependencies=\"0\"/>"));
    }
    let xml = fmi3(&vars)
        .replace("</ModelVariables>", &format!("</ModelVariables><ModelStructure>{structure}</ModelStructure>"));
    let dir = TempDir::new("unique-names").expect("dir");
    let fmu = Fmu::load(&described(&dir, "Wide", &xml)).expect("load");
    let md = fmu.description();
    assert_eq!(md.outputs.len(), N as usize);
    for (k, (index, deps)) in md.outputs.iter().enumerate() {
        assert_eq!(md.variables[*index].vr, k as u32 + 1);
        assert_eq!(deps.as_deref(), Some(&[0][..]));
        assert!(md.output_depends_on(*index, 0));
        assert!(!md.output_depends_on(*index, 1));
    }
}
