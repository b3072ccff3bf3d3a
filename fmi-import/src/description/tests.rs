//! The reader tested through the model it gives.

use super::*;

#[test]
fn an_annotation_before_the_type_element_leaves_the_variable_as_it_is() {
    let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="M" guid="g"><ModelVariables>
<ScalarVariable name="a" valueReference="0" causality="output"><Annotations><Tool name="t"/></Annotations><Real unit="m"/></ScalarVariable>
<ScalarVariable name="b" valueReference="1" causality="output"><Real/></ScalarVariable>
<ScalarVariable name="c" valueReference="2" causality="output"><Annotations/></ScalarVariable>
</ModelVariables></fmiModelDescription>"#;
    let err = ModelDescription::parse(xml).expect_err("c has no type");
    assert!(err.to_string().contains("variable 'c' has no type element"), "{err}");
    let md = ModelDescription::parse(&xml.replace("<Annotations/>", "<Real/>")).expect("md");
    let names: Vec<&str> = md.variables.iter().map(|v| v.name.as_str()).collect();
    assert_eq!(names, ["a", "b", "c"]);
    assert_eq!(md.variables[0].unit(), Some("m"));
}

const FMI2: &str = r#"<?xml version="1.0"?>
<fmiModelDescription fmiVersion="2.0" modelName="M" guid="{g}" unknownAttr="1">
  <CoSimulation modelIdentifier="m" canHandleVariableCommunicationStepSize="true"/>
  <UnitDefinitions><Unit name="m"/></UnitDefinitions>
  <TypeDefinitions><SimpleType name="Length"><Real unit="m" displayUnit="mm"/></SimpleType></TypeDefinitions>
  <ModelVariables>
<ScalarVariable name="u" valueReference="0" causality="input"><Real start="1" declaredType="Length"/></ScalarVariable>
<ScalarVariable name="x[1]" valueReference="1" causality="output"><Real/><Annotations><Tool name="t"/></Annotations></ScalarVariable>
<ScalarVariable name="x[2]" valueReference="2" causality="output"><Real unit="s"/></ScalarVariable>
<ScalarVariable name="n" valueReference="0" causality="parameter" variability="fixed"><Integer start="3"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="2" dependencies="1"/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>"#;

#[test]
fn fmi2_variables_units_and_dependencies() {
    let md = ModelDescription::parse(FMI2).expect("parse");
    assert_eq!(md.fmi_version, FmiVersion::Fmi2);
    assert_eq!(md.token, "{g}");
    assert_eq!(md.variables.len(), 4);
    let (_, u) = md.variable("u").expect("u");
    assert_eq!(u.unit(), Some("m"));
    assert_eq!(u.display_unit(), Some("mm"));
    assert_eq!(*u.start, ["1"]);
    assert_eq!(md.variables[3].ty, VarType::Int32);
    assert_eq!(md.variables[3].variability, Variability::Fixed);
    assert!(md.output_depends_on(1, 0));
    assert!(!md.output_depends_on(2, 0));
}

const FMI3: &str = r#"<fmiModelDescription fmiVersion="3.0" modelName="M" instantiationToken="t">
  <CoSimulation modelIdentifier="m" fixedInternalStepSize="1e-3" mightReturnEarlyFromDoStep="true"/>
  <TypeDefinitions><Float64Type name="P" unit="m"/></TypeDefinitions>
  <ModelVariables>
<Float64 name="time" valueReference="0" causality="independent"/>
<UInt64 name="n" valueReference="5" causality="structuralParameter" variability="fixed" start="2"/>
<Float64 name="A" valueReference="1" causality="output" declaredType="P" start="1 2 3 4 5 6"><Dimension start="3"/><Dimension valueReference="5"/></Float64>
<String name="s" valueReference="2" causality="parameter" variability="fixed"><Start value="a b"/></String>
  </ModelVariables>
  <ModelStructure><Output valueReference="1"/></ModelStructure>
</fmiModelDescription>"#;

#[test]
fn fmi3_arrays_structural_dimensions_and_string_start() {
    let md = ModelDescription::parse(FMI3).expect("parse");
    assert_eq!(md.fmi_version, FmiVersion::Fmi3);
    let cs = md.co_simulation.as_ref().expect("cs");
    assert_eq!(cs.fixed_internal_step_size, Some(1e-3));
    assert!(cs.might_return_early);
    let (i, a) = md.variable("A").expect("A");
    assert_eq!(a.unit(), Some("m"));
    assert_eq!(a.start.len(), 6);
    assert_eq!(md.element_count(i).expect("count"), 6);
    assert_eq!(*md.variables[3].start, ["a b"]);
    // No dependencies attribute: depends on everything.
    assert!(md.output_depends_on(i, 0));
}

#[test]
fn a_plain_variable_is_small_and_keeps_nothing_on_the_heap() {
    assert!(std::mem::size_of::<Variable>() <= 64, "{}", std::mem::size_of::<Variable>());
    let md = ModelDescription::parse(FMI2).expect("parse");
    let x = &md.variables[1];
    assert!(x.details.is_none() && x.start.is_empty());
    assert_eq!(
        (x.unit(), x.display_unit(), x.description(), x.initial(), x.dimensions()),
        (None, None, None, None, &[][..])
    );
    let u = Variable::new("u", 0, VarType::Float64, Causality::Input, Variability::Continuous)
        .with_unit("m")
        .with_description("d")
        .with_dimensions(vec![Dimension::Fixed(2)]);
    assert_eq!((u.unit(), u.description(), u.dimensions()), (Some("m"), Some("d"), &[Dimension::Fixed(2)][..]));
}

#[test]
fn other_types_print_as_their_element_names() {
    let more = r#"<Clock name="c" valueReference="9"/><Enumeration name="e" valueReference="10"/></ModelVariables>"#;
    let xml = FMI3.replace("</ModelVariables>", more);
    let md = ModelDescription::parse(&xml).expect("parse");
    let types: Vec<String> = md.variables.iter().map(|v| v.ty.to_string()).collect();
    assert_eq!(types, ["Float64", "UInt64", "Float64", "String", "Clock", "Enumeration"]);
    assert_eq!(format!("{:?}", md.variables[1].ty), r#"Unsupported("UInt64")"#);
}

#[test]
fn start_children_follow_a_start_attribute() {
    let xml = FMI3
        .replace(r#"<Start value="a b"/>"#, r#"<Start value="a b"/><Start value="c"/>"#)
        .replace(r#"<String name="s" valueReference="2""#, r#"<String name="s" valueReference="2" start="z""#);
    let md = ModelDescription::parse(&xml).expect("parse");
    assert_eq!(*md.variables[3].start, ["z", "a b", "c"]);
}

#[test]
fn outputs_listed_before_their_variables_are_resolved_once_all_are_read() {
    let early = r#"<ModelStructure><Outputs><Unknown index="2" dependencies="1"/><Unknown index="3" dependencies=""/></Outputs></ModelStructure>"#;
    let xml = FMI2.replace(early, "").replace("<ModelVariables>", &format!("{early}<ModelVariables>"));
    let md = ModelDescription::parse(&xml).expect("parse");
    assert_eq!(md.outputs, [(1, Some(vec![0])), (2, Some(vec![]))]);
    let both = FMI2.replace(
        "<ModelVariables>",
        r#"<ModelStructure><Outputs><Unknown index="4"/></Outputs></ModelStructure><ModelVariables>"#,
    );
    let md = ModelDescription::parse(&both).expect("parse");
    assert_eq!(md.outputs, [(3, None), (1, Some(vec![0])), (2, Some(vec![]))]);
    let unknown = FMI2.replace(r#"dependencies="1""#, r#"dependencies="1 5""#);
    let e = ModelDescription::parse(&unknown).expect_err("index 5");
    assert_eq!(e.message(), "ModelStructure refers to variable index 5, which does not exist");
    let e =
        ModelDescription::parse(&FMI3.replace(r#"<Output valueReference="1"/>"#, r#"<Output valueReference="7"/>"#))
            .expect_err("vr 7");
    assert_eq!(e.message(), "ModelStructure refers to value reference 7, which does not exist");
}

#[test]
fn an_attribute_given_twice_reads_as_its_last_value_escaped_or_not() {
    for description in ["plain", "x &amp; y"] {
        let xml = FMI2.replace(
            r#"<ScalarVariable name="n" valueReference="0""#,
            &format!(r#"<ScalarVariable name="m" valueReference="0" name="n" description="{description}""#),
        );
        let md = ModelDescription::parse(&xml).expect("parse");
        let n = &md.variables[3];
        assert_eq!((n.name.as_str(), n.description()), ("n", Some(description.replace("&amp;", "&").as_str())));
    }
}

#[test]
fn malformed_or_foreign_documents_are_errors() {
    assert!(ModelDescription::parse("<html/>").is_err());
    assert!(ModelDescription::parse("<fmiModelDescription fmiVersion=\"1.0\"/>").is_err());
    assert!(ModelDescription::parse("<fmiModelDescription fmiVersion=\"2.0\"><a></b></fmiModelDescription>").is_err());
}
