//! The FMI 3.0 scalar flavour: its description lists one scalar per element with the FMI 2.0
//! names, and the same `fmi3*` functions serve its element VRs next to the array VRs, with the
//! same values.

use std::collections::HashMap;
use std::ffi::{c_char, CStr};

use quadfmi_fmi_export::description::{fmi2_xml, fmi3_scalar_xml, fmi3_xml};
use quadfmi_fmi_export::fmi3::Fmi3Status;
use quadfmi_fmi_export::value_refs::FMI3_SCALAR_BASE;
use quadfmi_fmi_export::Model;

use crate::drive::{fmi3_new, fmi3_reals, fmi3_start, fmi3_step, refs3, refs3_scalar};
use crate::importer::{parse, Log, Node};
use crate::model::{Dahlquist, TOKEN};
use crate::*;

fn variables(root: &Node) -> Vec<&Node> {
    root.child("ModelVariables").unwrap().children.iter().collect()
}

/// Reads `vrs` with one fmi3GetFloat64 call and `n` values.
fn get(instance: *mut std::ffi::c_void, vrs: &[u32], n: usize) -> (Fmi3Status, Vec<f64>) {
    let mut values = vec![f64::NAN; n];
    let status = unsafe { fmi3GetFloat64(instance, vrs.as_ptr(), vrs.len(), values.as_mut_ptr(), n) };
    (status, values)
}

#[test]
fn description_has_one_scalar_per_element_named_and_numbered_from_fmi2() {
    let scalar = parse(&fmi3_scalar_xml::<Dahlquist>());
    let fmi2 = parse(&fmi2_xml::<Dahlquist>());
    let arrays = parse(&fmi3_xml::<Dahlquist>());
    assert_eq!(scalar.attr("fmiVersion"), Some("3.0"));
    assert_eq!(scalar.attr("instantiationToken"), Some(TOKEN));
    assert_eq!(scalar.attr("variableNamingConvention"), Some("structured"));
    // Everything before ModelVariables is the array flavour's (units, types, capabilities).
    for section in ["CoSimulation", "UnitDefinitions", "TypeDefinitions", "DefaultExperiment"] {
        assert_eq!(format!("{:?}", scalar.child(section)), format!("{:?}", arrays.child(section)), "{section}");
    }

    let ours = variables(&scalar);
    let theirs = variables(&fmi2);
    assert_eq!(ours.len(), theirs.len());
    let array_by_name: HashMap<&str, &Node> =
        variables(&arrays).into_iter().map(|v| (v.attr("name").unwrap(), v)).collect();
    for (ours, theirs) in ours.iter().zip(&theirs) {
        let name = ours.attr("name").unwrap();
        assert_eq!(Some(name), theirs.attr("name"));
        assert!(ours.all("Dimension").is_empty(), "{name} is a scalar");
        let fmi2_vr: u32 = theirs.attr("valueReference").unwrap().parse().unwrap();
        let expected = if name == "time" { 0 } else { FMI3_SCALAR_BASE + fmi2_vr };
        assert_eq!(ours.attr("valueReference"), Some(expected.to_string().as_str()), "{name}");
        // Causality, variability, declaredType, range: those of the array it belongs to.
        let array = array_by_name[name.split('[').next().unwrap()];
        for key in ["causality", "variability", "initial", "declaredType", "min", "max"] {
            assert_eq!(ours.attr(key), array.attr(key), "{name} {key}");
        }
        assert_eq!(ours.name, array.name, "{name}: same type element");
        // Start values element by element: the FMI 2.0 ones.
        let typed = theirs.children.first().unwrap();
        let start = ours.attr("start").or(ours.child("Start").and_then(|s| s.attr("value")));
        assert_eq!(start, typed.attr("start"), "{name} start");
    }

    // Outputs and initial unknowns per element; y and mat depend on u's element VR.
    let refs = refs3_scalar();
    let vr = |name: &str| refs[name].to_string();
    let structure = scalar.child("ModelStructure").unwrap();
    let outputs: Vec<(&str, &str)> = structure
        .all("Output")
        .iter()
        .map(|o| (o.attr("valueReference").unwrap(), o.attr("dependencies").unwrap()))
        .collect();
    let mut expected = vec![(vr("x"), String::new())];
    for name in ["y[1]", "y[2]", "y[3]", "mat[1,1]", "mat[1,2]", "mat[2,1]", "mat[2,2]"] {
        expected.push((vr(name), vr("u")));
    }
    expected.push((vr("steps"), String::new()));
    let expected: Vec<(&str, &str)> = expected.iter().map(|(a, b)| (a.as_str(), b.as_str())).collect();
    assert_eq!(outputs, expected);
    let initial: Vec<&str> =
        structure.all("InitialUnknown").iter().map(|u| u.attr("valueReference").unwrap()).collect();
    let names = ["x", "y[1]", "y[2]", "y[3]", "mat[1,1]", "mat[1,2]", "mat[2,1]", "mat[2,2]"];
    let expected: Vec<String> = names.iter().chain(&["tau", "steps"]).map(|n| vr(n)).collect();
    assert_eq!(initial, expected);
}

#[test]
fn element_vrs_and_array_vrs_address_the_same_values() {
    let (arrays, scalars) = (refs3(), refs3_scalar());
    let log = Log::new();
    let instance = fmi3_new(&log);
    let (k, x0, u) = (0.5, -2.0, 1.25);
    unsafe {
        // Parameters through element VRs, read back through the array flavour's VRs.
        let vrs = [scalars["k"], scalars["x0"]];
        assert_eq!(fmi3SetFloat64(instance, vrs.as_ptr(), 2, [k, x0].as_ptr(), 2), Fmi3Status::Ok);
        fmi3_start(instance);
        assert_eq!(fmi3_reals(instance, arrays["k"], 1), [k]);
        assert_eq!(fmi3SetFloat64(instance, &scalars["u"], 1, &u, 1), Fmi3Status::Ok);
        // One element of an array input, then the whole array through its array VR.
        assert_eq!(fmi3SetFloat64(instance, &scalars["hold[2]"], 1, &7.5, 1), Fmi3Status::Ok);
        assert_eq!(fmi3_reals(instance, arrays["hold"], 2), [0.5, 7.5]);
        let whole = [3.0, 4.0];
        let status = fmi3SetFloat64(instance, &arrays["hold"], 1, whole.as_ptr(), 2);
        assert_eq!(status, Fmi3Status::Ok);
        let hold = [scalars["hold[1]"], scalars["hold[2]"]];
        assert_eq!(get(instance, &hold, 2), (Fmi3Status::Ok, whole.to_vec()));
    }
    let mut t = 0.0;
    for _ in 0..4 {
        assert_eq!(fmi3_step(instance, t, 0.25).0, Fmi3Status::Ok);
        t += 0.25;
    }
    // Every element of every output, both ways.
    for (name, n) in [("x", 1), ("y", 3), ("mat", 4)] {
        let whole = fmi3_reals(instance, arrays[name], n);
        let elements: Vec<u32> = if n == 1 {
            vec![scalars[name]]
        } else if name == "y" {
            (1..=3).map(|i| scalars[&format!("y[{i}]")]).collect()
        } else {
            ["mat[1,1]", "mat[1,2]", "mat[2,1]", "mat[2,2]"].map(|e| scalars[e]).to_vec()
        };
        assert_eq!(get(instance, &elements, n), (Fmi3Status::Ok, whole.clone()), "{name}");
        // The model's own numbers, not just agreement.
        let x = Dahlquist::exact_step(k, x0, u, 1.0);
        assert!((whole[0] - x).abs() < 1e-12, "{name}: {whole:?} vs x = {x}");
    }
    // Both flavours mixed in one call, with time: nValues counts elements.
    let vrs = [arrays["y"], scalars["mat[2,1]"], 0, scalars["y[3]"]];
    let (status, values) = get(instance, &vrs, 6);
    assert_eq!(status, Fmi3Status::Ok);
    let y = fmi3_reals(instance, arrays["y"], 3);
    assert_eq!(values, [y[0], y[1], y[2], u, t, y[2]]);
    unsafe {
        // Int32, Boolean and String variables have element VRs too.
        let mut steps = 0;
        assert_eq!(fmi3GetInt32(instance, &scalars["steps"], 1, &mut steps, 1), Fmi3Status::Ok);
        assert_eq!(steps, 4);
        let mut exact = [false];
        let status = fmi3GetBoolean(instance, &scalars["exact"], 1, exact.as_mut_ptr(), 1);
        assert_eq!((status, exact), (Fmi3Status::Ok, [true]));
        let mut label: *const c_char = std::ptr::null();
        assert_eq!(fmi3GetString(instance, &scalars["label"], 1, &mut label, 1), Fmi3Status::Ok);
        assert_eq!(CStr::from_ptr(label).to_str(), Ok("a 100% <label>"));
        fmi3FreeInstance(instance);
    }
    assert!(log.entries().is_empty(), "{:?}", log.entries());
}

#[test]
fn element_vrs_are_checked_like_any_other() {
    let scalars = refs3_scalar();
    let n_elements: u32 = Dahlquist::variables().iter().map(|v| v.len() as u32).sum();
    for (vrs, n, says) in [
        (vec![scalars["y[2]"]], 3, "nValues = 3, but the value references have 1 elements"),
        (vec![FMI3_SCALAR_BASE], 1, "unknown value reference 1000000"),
        (vec![FMI3_SCALAR_BASE + n_elements + 1], 1, "unknown value reference"),
        (vec![scalars["steps"]], 1, "is of type Int32, not Float64"),
    ] {
        let log = Log::new();
        let instance = fmi3_new(&log);
        fmi3_start(instance);
        assert_eq!(get(instance, &vrs, n).0, Fmi3Status::Error, "{vrs:?}");
        assert!(log.has(&["fmi3GetFloat64", says]), "{:?}", log.entries());
        unsafe { fmi3FreeInstance(instance) };
    }
    // Settability follows the variable: an output element is refused, naming the element.
    let log = Log::new();
    let instance = fmi3_new(&log);
    fmi3_start(instance);
    let status = unsafe { fmi3SetFloat64(instance, &scalars["y[2]"], 1, &1.0, 1) };
    assert_eq!(status, Fmi3Status::Error);
    assert!(log.has(&["fmi3SetFloat64", "'y[2]' cannot be set"]), "{:?}", log.entries());
    unsafe { fmi3FreeInstance(instance) };
}

#[test]
fn the_library_hands_out_the_scalar_description() {
    let text = unsafe { CStr::from_ptr(fmi_export_model_description(30)) };
    assert_eq!(text.to_str().unwrap(), fmi3_scalar_xml::<Dahlquist>());
    assert_eq!(fmi_export_model_description(30), text.as_ptr());
    assert!(fmi_export_model_description(31).is_null());
}
