//! FMUs and files built to break the importer: each must be refused with a message naming the
//! culprit, and nothing outside the unpacked FMU may be loaded.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use quadfmi_fmi_import::description::{ModelDescription, MAX_ELEMENTS_PER_VARIABLE};
use quadfmi_fmi_import::temp_dir::TempDir;
use quadfmi_fmi_import::{ErrorKind, Fmu, InstanceOptions};

use crate::util::fmu;

/// Copies the FMU at `src` to `dir/<name>.fmu`, passing every entry through `patch` (which gets
/// the entry name and its bytes and returns the bytes to write).
fn rewritten_fmu(src: &Path, dir: &Path, name: &str, patch: impl Fn(&str, Vec<u8>) -> Vec<u8>) -> PathBuf {
    let out_path = dir.join(format!("{name}.fmu"));
    let mut input = zip::ZipArchive::new(std::fs::File::open(src).expect("open")).expect("zip");
    let mut out = zip::ZipWriter::new(std::fs::File::create(&out_path).expect("create"));
    for i in 0..input.len() {
        let mut entry = input.by_index(i).expect("entry");
        let entry_name = entry.name().expect("name").to_string();
        if entry.is_dir() {
            continue;
        }
        let mut data = Vec::new();
        entry.read_to_end(&mut data).expect("read");
        let data = patch(&entry_name, data);
        out.start_file(entry_name, zip::write::SimpleFileOptions::default()).expect("start");
        out.write_all(&data).expect("write");
    }
    out.finish().expect("finish");
    out_path
}

/// The Reference BouncingBall with another `modelIdentifier`.
fn ball_identified_as(dir: &Path, identifier: &str) -> PathBuf {
    rewritten_fmu(&fmu("fmi3-reference/BouncingBall.fmu"), dir, "Renamed", |entry, data| {
        if entry != "modelDescription.xml" {
            return data;
        }
        String::from_utf8(data)
            .expect("utf8")
            .replace("modelIdentifier=\"BouncingBall\"", &format!("modelIdentifier=\"{identifier}\""))
            .into_bytes()
    })
}

/// A working FMI 3.0 library placed outside any FMU, at `dir/evil.so`, so that loading it
/// would succeed if the importer followed the identifier out of the FMU.
fn library_outside(dir: &Path) -> PathBuf {
    let mut zip =
        zip::ZipArchive::new(std::fs::File::open(fmu("fmi3-reference/BouncingBall.fmu")).expect("open")).expect("zip");
    let mut data = Vec::new();
    zip.by_name("binaries/x86_64-linux/BouncingBall.so").expect("entry").read_to_end(&mut data).expect("read");
    let outside = dir.join("evil.so");
    std::fs::write(&outside, data).expect("write");
    outside
}

#[cfg(all(target_os = "linux", target_arch = "x86_64"))]
#[test]
fn a_model_identifier_cannot_load_a_library_from_outside_the_fmu() {
    let dir = TempDir::new("hostile-identifier").expect("dir");
    let outside = library_outside(dir.path());
    let stem = outside.with_extension("");
    // binaries/x86_64-linux/ is three folders below the unpacked FMU's folder in the temp area;
    // enough `..` reach the root whatever the depth.
    let climbing = format!("{}{}", "../".repeat(16), stem.to_string_lossy().trim_start_matches('/'));
    for identifier in [stem.to_string_lossy().into_owned(), climbing, "sub/BouncingBall".to_string()] {
        let path = ball_identified_as(dir.path(), &identifier);
        let e = match Fmu::load(&path) {
            Err(e) => e,
            Ok(f) => match f.instantiate("ball", &InstanceOptions::default()) {
                Ok(_) => panic!("modelIdentifier=\"{identifier}\" loaded a library from outside the FMU"),
                Err(e) => e,
            },
        };
        assert_eq!(e.kind(), ErrorKind::ModelDescription, "{identifier}: {e}");
        let text = e.to_string();
        assert!(text.contains("modelIdentifier") && text.contains(&identifier), "{text}");
        assert!(text.contains("Renamed.fmu"), "{text}");
    }
}

#[test]
fn model_identifiers_must_be_c_identifiers() {
    let doc = |id: &str| {
        format!(
            r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t"><CoSimulation modelIdentifier="{id}"/></fmiModelDescription>"#
        )
    };
    for good in ["m", "Model_2", "_x"] {
        ModelDescription::parse(&doc(good)).unwrap_or_else(|e| panic!("{good}: {e}"));
    }
    for bad in ["", "..", "a/b", "a\\b", "2model", "a.b", "évil", "a b"] {
        let e = ModelDescription::parse(&doc(bad)).expect_err(bad);
        assert!(e.message().contains("modelIdentifier"), "{bad}: {e}");
    }
}

fn fmi3_with_array(dimensions: &str) -> String {
    format!(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <UInt64 name="n" valueReference="5" causality="structuralParameter" variability="fixed" start="N"/>
    <Float64 name="big" valueReference="1" causality="output">{dimensions}</Float64>
  </ModelVariables>
</fmiModelDescription>"#
    )
}

#[test]
fn huge_array_dimensions_are_errors_naming_the_variable() {
    for size in ["4000000000", "18446744073709551615", &(MAX_ELEMENTS_PER_VARIABLE + 1).to_string()] {
        let xml = fmi3_with_array(&format!("<Dimension start=\"{size}\"/>")).replace("start=\"N\"", "start=\"1\"");
        let e = ModelDescription::parse(&xml).expect_err(size);
        assert_eq!(e.kind(), ErrorKind::ModelDescription);
        assert!(e.message().contains("'big'") && e.message().contains("elements"), "{size}: {e}");
    }
    // Dimensions each small whose product overflows.
    let xml = fmi3_with_array(&"<Dimension start=\"4294967296\"/>".repeat(3)).replace("start=\"N\"", "start=\"1\"");
    assert!(ModelDescription::parse(&xml).expect_err("product").message().contains("'big'"));
    // The limit itself is accepted.
    let xml = fmi3_with_array(&format!("<Dimension start=\"{MAX_ELEMENTS_PER_VARIABLE}\"/>"))
        .replace("start=\"N\"", "start=\"1\"");
    let md = ModelDescription::parse(&xml).expect("at the limit");
    assert_eq!(md.element_count(1).expect("count"), MAX_ELEMENTS_PER_VARIABLE);
}

#[test]
fn a_huge_structural_parameter_dimension_is_refused_at_load_naming_the_variable_and_the_limit() {
    let limit = MAX_ELEMENTS_PER_VARIABLE.to_string();
    for n in ["4000000000", "18446744073709551615", &(MAX_ELEMENTS_PER_VARIABLE + 1).to_string()] {
        let xml =
            fmi3_with_array("<Dimension valueReference=\"5\"/>").replace("start=\"N\"", &format!("start=\"{n}\""));
        let e = ModelDescription::parse(&xml).expect_err(n);
        assert_eq!(e.kind(), ErrorKind::ModelDescription);
        let m = e.message();
        assert!(m.contains("'big'") && m.contains("'n'") && m.contains(n) && m.contains(&limit), "{n}: {e}");
    }
    // A structural parameter with no number for a start, or none at all.
    for start in ["start=\"-1\"", "start=\"many\"", ""] {
        let xml = fmi3_with_array("<Dimension valueReference=\"5\"/>").replace("start=\"N\"", start);
        let e = ModelDescription::parse(&xml).expect_err(start);
        assert!(e.message().contains("'big'") && e.message().contains("'n'"), "{start}: {e}");
    }
    // The limit itself is accepted, and the array has that many elements.
    let xml =
        fmi3_with_array("<Dimension valueReference=\"5\"/>").replace("start=\"N\"", &format!("start=\"{limit}\""));
    let md = ModelDescription::parse(&xml).expect("at the limit");
    assert_eq!(md.element_count(1).expect("count"), MAX_ELEMENTS_PER_VARIABLE);
}

/// FMI 3.0 requires every array dimension to be at least 1 before any configuration ("All
/// initial dimension sizes ... must be positive integers (i.e. not zero)").
#[test]
fn an_array_dimension_of_zero_is_refused_naming_the_variable() {
    let fixed =
        fmi3_with_array("<Dimension start=\"3\"/><Dimension start=\"0\"/>").replace("start=\"N\"", "start=\"1\"");
    let structural = fmi3_with_array("<Dimension valueReference=\"5\"/>").replace("start=\"N\"", "start=\"0\"");
    for (what, xml) in [("Dimension start", fixed), ("structural parameter", structural)] {
        let e = ModelDescription::parse(&xml).expect_err(what);
        assert_eq!(e.kind(), ErrorKind::ModelDescription);
        assert!(e.message().contains("'big'") && e.message().contains("at least 1"), "{what}: {e}");
    }
}

#[test]
fn the_total_number_of_array_elements_is_bounded() {
    let per = MAX_ELEMENTS_PER_VARIABLE;
    let many: String = (0..20)
        .map(|i| {
            format!(
                r#"<Float64 name="a{i}" valueReference="{}" causality="output"><Dimension start="{per}"/></Float64>"#,
                10 + i
            )
        })
        .collect();
    let xml = format!(
        r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t"><CoSimulation modelIdentifier="m"/><ModelVariables>{many}</ModelVariables></fmiModelDescription>"#
    );
    let e = ModelDescription::parse(&xml).expect_err("too many in total");
    assert!(e.message().contains("in total"), "{e}");
}

#[cfg(all(target_os = "linux", target_arch = "x86_64"))]
#[test]
fn a_library_that_is_not_elf_names_its_place_in_the_fmu_and_the_reason() {
    let dir = TempDir::new("hostile-binary").expect("dir");
    let path = rewritten_fmu(&fmu("fmi3-reference/BouncingBall.fmu"), dir.path(), "NotElf", |entry, data| {
        if entry == "binaries/x86_64-linux/BouncingBall.so" {
            b"#!/bin/sh\necho this is no library\n".to_vec()
        } else {
            data
        }
    });
    let f = Fmu::load(&path).expect("load");
    let Err(e) = f.instantiate("ball", &InstanceOptions::default()) else { panic!("a text file loaded as a library") };
    assert_eq!(e.kind(), ErrorKind::Library);
    let text = e.to_string();
    assert!(text.contains("NotElf.fmu"), "{text}");
    assert!(text.contains("binaries/x86_64-linux/BouncingBall.so"), "{text}");
    assert!(text.contains("invalid ELF header") || text.contains("file too short"), "reason missing: {text}");
    assert!(
        !text.contains(&std::env::temp_dir().join("quadfmi-fmu").to_string_lossy().into_owned()),
        "temp path in: {text}"
    );
}
