//! The generated modelDescription.xml, parsed back with quick-xml, says what the table says.

use std::collections::HashMap;
use std::ffi::CStr;

use quadfmi_fmi_export::description::{check_committed, fmi2_xml, fmi3_scalar_xml, fmi3_xml, validate};
use quadfmi_fmi_export::Model;

use crate::fmi_export_model_description;
use crate::importer::{parse, Node};
use crate::model::{Dahlquist, TOKEN};

fn variables(root: &Node) -> Vec<&Node> {
    root.child("ModelVariables").unwrap().children.iter().collect()
}

#[test]
fn the_table_is_valid() {
    validate::<Dahlquist>().unwrap();
}

#[test]
fn fmi2_description() {
    let root = parse(&fmi2_xml::<Dahlquist>());
    assert_eq!(root.name, "fmiModelDescription");
    assert_eq!(root.attr("fmiVersion"), Some("2.0"));
    assert_eq!(root.attr("guid"), Some(TOKEN));
    assert_eq!(root.attr("description"), Some("dx/dt = -k x + u <test model & \"quotes\">"));
    assert_eq!(root.attr("variableNamingConvention"), Some("structured"));
    let cs = root.child("CoSimulation").unwrap();
    for (key, value) in [
        ("modelIdentifier", "Dahlquist"),
        ("canHandleVariableCommunicationStepSize", "true"),
        ("canGetAndSetFMUstate", "true"),
        ("canSerializeFMUstate", "true"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("needsExecutionTool", "false"),
    ] {
        assert_eq!(cs.attr(key), Some(value), "{key}");
    }
    let experiment = root.child("DefaultExperiment").unwrap();
    assert_eq!(experiment.attr("stopTime").map(|s| s.parse::<f64>().unwrap()), Some(1.0));

    // One ScalarVariable per element, time first, VR = position - 1.
    let vars = variables(&root);
    let elements: usize = Dahlquist::variables().iter().map(|v| v.len()).sum();
    assert_eq!(vars.len(), 1 + elements);
    for (position, var) in vars.iter().enumerate() {
        assert_eq!(var.attr("valueReference"), Some(position.to_string().as_str()));
    }
    let by_name: HashMap<&str, &Node> = vars.iter().map(|v| (v.attr("name").unwrap(), *v)).collect();
    let time = by_name["time"];
    assert_eq!(time.attr("causality"), Some("independent"));
    assert_eq!(time.child("Real").unwrap().attr("start"), None);
    let names: Vec<&str> = vars.iter().map(|v| v.attr("name").unwrap()).collect();
    let mat = names.iter().position(|n| *n == "mat[1,1]").unwrap();
    assert_eq!(&names[mat..mat + 4], ["mat[1,1]", "mat[1,2]", "mat[2,1]", "mat[2,2]"]);
    assert_eq!(&names[mat - 3..mat], ["y[1]", "y[2]", "y[3]"]);

    // Start values from the default instance, none for calculated variables.
    let start = |name: &str, ty: &str| by_name[name].child(ty).unwrap().attr("start").map(str::to_string);
    assert_eq!(start("k", "Real").map(|s| s.parse::<f64>().unwrap()), Some(1.0));
    assert_eq!(start("u", "Real").map(|s| s.parse::<f64>().unwrap()), Some(0.0));
    assert_eq!(start("max_step", "Real").map(|s| s.parse::<f64>().unwrap()), Some(1e300));
    assert_eq!(start("substeps", "Integer").as_deref(), Some("1"));
    assert_eq!(start("exact", "Boolean").as_deref(), Some("true"));
    assert_eq!(start("label", "String").as_deref(), Some("a 100% <label>"));
    assert_eq!(start("x", "Real"), None);
    assert_eq!(start("tau", "Real"), None);
    assert_eq!(by_name["tau"].attr("causality"), Some("calculatedParameter"));
    assert_eq!(by_name["gain"].attr("variability"), Some("tunable"));
    let x = by_name["x"].child("Real").unwrap();
    assert_eq!((x.attr("unit"), x.attr("displayUnit")), (Some("m"), Some("ft")));

    // Units: only those used, with base exponents and display factors from the catalogue.
    let units: Vec<&Node> = root.child("UnitDefinitions").unwrap().all("Unit");
    let unit_names: Vec<&str> = units.iter().map(|u| u.attr("name").unwrap()).collect();
    assert_eq!(unit_names, ["s", "1/s", "m", "m/s"]);
    let metre_per_second = units[3].child("BaseUnit").unwrap();
    assert_eq!((metre_per_second.attr("m"), metre_per_second.attr("s")), (Some("1"), Some("-1")));
    let ft = units[2].child("DisplayUnit").unwrap();
    assert_eq!(ft.attr("name"), Some("ft"));
    assert!((ft.attr("factor").unwrap().parse::<f64>().unwrap() * 0.3048 - 1.0).abs() < 1e-15);

    // Every output listed with the 1-based indices of the inputs it depends on.
    let structure = root.child("ModelStructure").unwrap();
    let index_of = |name: &str| (names.iter().position(|n| *n == name).unwrap() + 1).to_string();
    let outputs: Vec<(String, String)> = structure
        .child("Outputs")
        .unwrap()
        .all("Unknown")
        .iter()
        .map(|u| (u.attr("index").unwrap().to_string(), u.attr("dependencies").unwrap().to_string()))
        .collect();
    let mut expected = vec![(index_of("x"), String::new())];
    for name in ["y[1]", "y[2]", "y[3]", "mat[1,1]", "mat[1,2]", "mat[2,1]", "mat[2,2]"] {
        expected.push((index_of(name), index_of("u")));
    }
    expected.push((index_of("steps"), String::new()));
    assert_eq!(outputs, expected);
    let initial: Vec<&str> =
        structure.child("InitialUnknowns").unwrap().all("Unknown").iter().map(|u| u.attr("index").unwrap()).collect();
    assert!(initial.contains(&index_of("tau").as_str()));
    assert!(initial.contains(&index_of("steps").as_str()));
    assert_eq!(initial.len(), expected.len() + 1);

    let categories: Vec<&str> =
        root.child("LogCategories").unwrap().all("Category").iter().map(|c| c.attr("name").unwrap()).collect();
    assert!(categories.contains(&"logStatusError") && categories.contains(&"logEvents"));
}

#[test]
fn fmi3_description() {
    let root = parse(&fmi3_xml::<Dahlquist>());
    assert_eq!(root.attr("fmiVersion"), Some("3.0"));
    assert_eq!(root.attr("instantiationToken"), Some(TOKEN));
    let cs = root.child("CoSimulation").unwrap();
    for (key, value) in [
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesIntermediateUpdate", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("hasEventMode", "false"),
    ] {
        assert_eq!(cs.attr(key), Some(value), "{key}");
    }
    assert_eq!(cs.attr("fixedInternalStepSize"), None, "the test model declares none");

    let types: HashMap<&str, &Node> = root
        .child("TypeDefinitions")
        .unwrap()
        .all("Float64Type")
        .into_iter()
        .map(|t| (t.attr("name").unwrap(), t))
        .collect();
    let vars = variables(&root);
    assert_eq!(vars.len(), 1 + Dahlquist::variables().len());
    let by_name: HashMap<&str, &Node> = vars.iter().map(|v| (v.attr("name").unwrap(), *v)).collect();
    for (var, node) in Dahlquist::variables().iter().zip(&vars[1..]) {
        assert_eq!(node.attr("name"), Some(var.name));
        // Units only through declaredType, never on the variable itself.
        assert_eq!(node.attr("unit"), None, "{}", var.name);
        assert_eq!(node.attr("displayUnit"), None, "{}", var.name);
        match var.unit {
            Some(unit) => {
                let ty = types[node.attr("declaredType").expect("declaredType")];
                assert_eq!(ty.attr("unit"), Some(unit), "{}", var.name);
                assert_eq!(ty.attr("displayUnit"), var.display_unit, "{}", var.name);
            }
            None => assert_eq!(node.attr("declaredType"), None, "{}", var.name),
        }
        let dims: Vec<usize> =
            node.all("Dimension").iter().map(|d| d.attr("start").unwrap().parse().unwrap()).collect();
        assert_eq!(dims, var.shape, "{}", var.name);
    }
    assert_eq!(types[by_name["time"].attr("declaredType").unwrap()].attr("unit"), Some("s"));
    assert_eq!(by_name["time"].attr("causality"), Some("independent"));
    assert_eq!(by_name["time"].attr("start"), None);
    assert_eq!(by_name["k"].name, "Float64");
    assert_eq!(by_name["substeps"].name, "Int32");
    assert_eq!(by_name["exact"].name, "Boolean");
    assert_eq!(by_name["label"].child("Start").unwrap().attr("value"), Some("a 100% <label>"));
    assert_eq!(by_name["y"].attr("start"), None);

    let structure = root.child("ModelStructure").unwrap();
    let vr = |name: &str| by_name[name].attr("valueReference").unwrap().to_string();
    let outputs: Vec<(String, String)> = structure
        .all("Output")
        .iter()
        .map(|o| (o.attr("valueReference").unwrap().to_string(), o.attr("dependencies").unwrap().to_string()))
        .collect();
    assert_eq!(
        outputs,
        [(vr("x"), String::new()), (vr("y"), vr("u")), (vr("mat"), vr("u")), (vr("steps"), String::new())]
    );
    let initial: Vec<String> =
        structure.all("InitialUnknown").iter().map(|u| u.attr("valueReference").unwrap().to_string()).collect();
    assert_eq!(initial, [vr("x"), vr("y"), vr("mat"), vr("tau"), vr("steps")]);
}

#[test]
fn the_library_hands_out_the_same_xml() {
    let fmi2 = unsafe { CStr::from_ptr(fmi_export_model_description(2)) };
    assert_eq!(fmi2.to_str().unwrap(), fmi2_xml::<Dahlquist>());
    let fmi3 = unsafe { CStr::from_ptr(fmi_export_model_description(3)) };
    assert_eq!(fmi3.to_str().unwrap(), fmi3_xml::<Dahlquist>());
    // Built once: the same pointer each time.
    assert_eq!(fmi_export_model_description(3), fmi3.as_ptr());
    assert!(fmi_export_model_description(1).is_null());
}

#[test]
fn check_committed_compares_both_files() {
    let dir = std::env::temp_dir().join(format!("fmi-export-check-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let missing = check_committed::<Dahlquist>(&dir).unwrap_err().to_string();
    assert!(missing.contains("UPDATE_MODEL_DESCRIPTION=1"), "{missing}");
    let all = [
        ("fmi2", fmi2_xml::<Dahlquist>()),
        ("fmi3", fmi3_xml::<Dahlquist>()),
        ("fmi3-scalar", fmi3_scalar_xml::<Dahlquist>()),
    ];
    for (version, xml) in &all[..2] {
        std::fs::create_dir_all(dir.join(version)).unwrap();
        std::fs::write(dir.join(version).join("modelDescription.xml"), xml).unwrap();
    }
    let no_scalar = check_committed::<Dahlquist>(&dir).unwrap_err().to_string();
    assert!(no_scalar.contains("fmi3-scalar") && no_scalar.contains("cannot be read"), "{no_scalar}");
    let (version, xml) = &all[2];
    std::fs::create_dir_all(dir.join(version)).unwrap();
    std::fs::write(dir.join(version).join("modelDescription.xml"), xml).unwrap();
    check_committed::<Dahlquist>(&dir).unwrap();
    std::fs::write(dir.join("fmi3").join("modelDescription.xml"), "stale").unwrap();
    let stale = check_committed::<Dahlquist>(&dir).unwrap_err().to_string();
    assert!(stale.contains("fmi3") && stale.contains("differs"), "{stale}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn output_is_deterministic() {
    assert_eq!(fmi2_xml::<Dahlquist>(), fmi2_xml::<Dahlquist>());
    assert_eq!(fmi3_xml::<Dahlquist>(), fmi3_xml::<Dahlquist>());
    assert_eq!(fmi3_scalar_xml::<Dahlquist>(), fmi3_scalar_xml::<Dahlquist>());
}
