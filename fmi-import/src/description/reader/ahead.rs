//! The two long lists of a large description, its variables and its outputs, read on two
//! cores: while the parser reads the first half of a list, another thread reads the second
//! half, and the parser takes that over when it arrives where the other thread began (saves
//! about 45 % of parsing 10^6 variables and outputs).
//!
//! The result is the one a single reading gives, message for message, because the other thread
//! reads the same bytes in the same state: it begins at a `<` that opens an element of the list,
//! with the parser's stack there, and stops before the `</` that closes the list. Its part is
//! taken over only if the parser comes to an event boundary at exactly that `<` with that stack
//! and no variable open, and the other thread read its part without an error, a duplicate of an
//! earlier value reference or too many array elements. Otherwise the parser reads on itself,
//! and errors come out as they always do. Outputs are only collected by the other thread: the
//! parser resolves them as it resolves its own, in document order.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc::{self, Receiver};
use std::thread::Scope;

use quick_xml::events::Event;

use super::{fmi3_type, local_name, FmiVersion, Parent, Parser, Scratch, Variable, MAX_ELEMENTS_PER_FMU};
use rustc_hash::FxHashMap;

/// Below this many bytes a list is read on one thread: the other thread's start (about 0.1 ms)
/// is worth it only for thousands of elements.
const SPLIT_ABOVE: usize = 1 << 20;

/// Where the other thread begins.
#[derive(Debug, Clone, Copy)]
pub(super) enum Split {
    /// Halfway through each list longer than [`SPLIT_ABOVE`] bytes, on a machine with two
    /// cores or more.
    Auto,
    /// At this byte, in the variables or the outputs, whatever the document's length (to check
    /// that both readings agree).
    At(usize),
}

/// A part of a list for the other thread: from byte `from`, inside the elements `stack`, with
/// its variables before byte `variables_end`.
struct Part {
    from: usize,
    stack: Vec<Parent>,
    variables_end: usize,
}

/// What the other thread read of a part.
struct Read {
    /// The byte where the `</` that closes the list begins.
    to: usize,
    variables: Vec<Variable>,
    vrs: FxHashMap<u32, usize>,
    array_elements: usize,
    /// ModelStructure outputs as written: FMI 2.0 index or FMI 3.0 value reference, and
    /// dependencies.
    outputs: Vec<(u64, Option<Vec<u64>>)>,
}

/// The parts the other thread reads, in document order, and their results as they come.
pub(super) struct ReadAhead<'scope> {
    parts: Vec<Part>,
    next: usize,
    results: Receiver<Option<Read>>,
    /// The first part still wanted: the other thread gives up those before it.
    wanted: &'scope AtomicUsize,
}

impl<'scope> ReadAhead<'scope> {
    /// Starts the other thread on the lists of `parser`, which has just opened
    /// `<ModelVariables>` and is at byte `at`; `None` if the document is read on one thread.
    pub(super) fn start<'x: 'scope>(
        scope: &'scope Scope<'scope, '_>,
        wanted: &'scope AtomicUsize,
        parser: &Parser<'x>,
        at: usize,
        split: Split,
    ) -> Option<ReadAhead<'scope>> {
        let (xml, version) = (parser.xml, parser.version?);
        let bytes = xml.as_bytes();
        let variables_end = memchr::memmem::rfind(bytes, b"ModelVariables>").filter(|&end| end > at)?;
        let outputs_end = match version {
            FmiVersion::Fmi2 => memchr::memmem::rfind(bytes, b"Outputs>"),
            FmiVersion::Fmi3 => memchr::memmem::rfind(bytes, b"ModelStructure>"),
        };
        let outputs = outputs_end.filter(|&end| end > variables_end).map(|end| (variables_end, end));
        let part_of_variables = |from| Part { from, stack: parser.stack.clone(), variables_end };
        let part_of_outputs = |from| Part { from, stack: outputs_stack(version), variables_end: from };
        let parts = match split {
            Split::At(from) if from < variables_end => vec![part_of_variables(from)],
            Split::At(from) => vec![part_of_outputs(from)],
            Split::Auto => {
                if !std::thread::available_parallelism().is_ok_and(|n| n.get() > 1) {
                    return None;
                }
                let half = |(begin, end): (usize, usize), is_element: &dyn Fn(&str) -> bool| {
                    (end - begin > SPLIT_ABOVE)
                        .then(|| first_element(&xml[..end], begin + (end - begin) / 2, is_element))?
                };
                let variable = |name: &str| match version {
                    FmiVersion::Fmi2 => name == "ScalarVariable",
                    FmiVersion::Fmi3 => fmi3_type(name).is_some(),
                };
                let output = |name: &str| name == if version == FmiVersion::Fmi2 { "Unknown" } else { "Output" };
                let variables = half((at, variables_end), &variable).map(part_of_variables);
                let outputs = outputs.and_then(|region| half(region, &output)).map(part_of_outputs);
                variables.into_iter().chain(outputs).collect()
            }
        };
        if parts.is_empty() || parts.iter().any(|p| p.from > xml.len() || !xml.is_char_boundary(p.from)) {
            return None;
        }
        let helpers = parts.iter().map(|part| (helper(parser, part, version), part.from, part.variables_end));
        let helpers = helpers.collect::<Vec<_>>();
        let (sender, results) = mpsc::channel();
        let read = move || {
            for (i, (mut helper, from, variables_end)) in helpers.into_iter().enumerate() {
                helper.variables = super::table_for(&xml[from..variables_end.max(from)]);
                let read = (wanted.load(Ordering::Relaxed) <= i).then(|| read_part(helper, from, i, wanted)).flatten();
                if sender.send(read).is_err() {
                    return;
                }
            }
        };
        std::thread::Builder::new().name("description".into()).spawn_scoped(scope, read).ok()?;
        Some(ReadAhead { parts, next: 0, results, wanted })
    }

    /// The byte where the next part begins, if one is left.
    pub(super) fn next_from(&self) -> Option<usize> {
        self.parts.get(self.next).map(|p| p.from)
    }

    /// Hands the next part to `parser`, which has come to byte `at` (at or past the part's
    /// beginning) and reads on from the byte returned; `None` if it reads on itself from `at`.
    pub(super) fn hand_over(&mut self, parser: &mut Parser<'_>, at: usize) -> Option<usize> {
        let i = self.next;
        let part = self.parts.get(i)?;
        self.next += 1;
        let boundary = at == part.from && parser.stack == part.stack && !parser.open_fmi2 && parser.open_fmi3.is_none();
        if !boundary {
            self.wanted.fetch_max(i + 1, Ordering::Relaxed);
        }
        // A result for every part comes in order, at once for one given up.
        let read = self.results.recv().ok().flatten().filter(|_| boundary)?;
        let duplicate = read.vrs.keys().any(|vr| parser.vrs.contains_key(vr));
        if duplicate || parser.array_elements + read.array_elements > MAX_ELEMENTS_PER_FMU {
            return None;
        }
        let offset = parser.variables.len();
        parser.vrs.extend(read.vrs.into_iter().map(|(vr, i)| (vr, i + offset)));
        parser.array_elements += read.array_elements;
        parser.variables.extend(read.variables);
        for (key, deps) in read.outputs {
            parser.push_output(key, deps);
        }
        #[cfg(test)]
        tests::TAKEN_OVER.with(|n| n.set(n.get() + 1));
        Some(read.to)
    }
}

impl Drop for ReadAhead<'_> {
    /// Stops the other thread early: nothing more of it is wanted.
    fn drop(&mut self) {
        self.wanted.store(usize::MAX, Ordering::Relaxed);
    }
}

/// The elements open around FMI 2.0 `<Unknown>` outputs or FMI 3.0 `<Output>` ones.
fn outputs_stack(version: FmiVersion) -> Vec<Parent> {
    match version {
        FmiVersion::Fmi2 => vec![Parent::Other, Parent::ModelStructure, Parent::Outputs],
        FmiVersion::Fmi3 => vec![Parent::Other, Parent::ModelStructure],
    }
}

/// A parser for the other thread to read `part` with, as `parser` would read it.
fn helper<'x>(parser: &Parser<'x>, part: &Part, version: FmiVersion) -> Parser<'x> {
    Parser {
        xml: parser.xml,
        version: Some(version),
        types: parser.types.clone(),
        stack: part.stack.clone(),
        raw_outputs: Some(Vec::new()),
        ..Parser::default()
    }
}

/// The byte of the first element at or after byte `begin` of `xml` whose local name
/// `is_element` accepts (where an element of a list begins, unless the name is met deeper down
/// or in a comment).
fn first_element(xml: &str, begin: usize, is_element: &dyn Fn(&str) -> bool) -> Option<usize> {
    let bytes = xml.as_bytes();
    memchr::memchr_iter(b'<', &bytes[begin..]).map(|i| begin + i).find(|&at| {
        let name = &bytes[at + 1..];
        let len = name.iter().position(|&b| matches!(b, b' ' | b'\t' | b'\r' | b'\n' | b'/' | b'>'));
        std::str::from_utf8(&name[..len.unwrap_or(name.len())]).is_ok_and(|name| is_element(local_name(name)))
    })
}

/// Reads with `parser` part `i` of the document, from byte `from` to the `</` that closes the
/// list it is in; `None` on an error, at the document's end, or once `wanted` is past `i`.
fn read_part(mut parser: Parser<'_>, from: usize, i: usize, wanted: &AtomicUsize) -> Option<Read> {
    let depth = parser.stack.len();
    let mut reader = quick_xml::Reader::from_str(&parser.xml[from..]);
    let mut scratch = Scratch::default();
    for events in 0u64.. {
        if parser.stack.len() == depth && reader.get_ref().starts_with(b"</") {
            return Some(Read {
                to: from + reader.buffer_position() as usize,
                variables: parser.variables,
                vrs: parser.vrs,
                array_elements: parser.array_elements,
                outputs: parser.raw_outputs.unwrap_or_default(),
            });
        }
        if events % 4096 == 0 && wanted.load(Ordering::Relaxed) > i {
            return None;
        }
        match reader.read_event() {
            Ok(Event::Eof) | Err(_) => return None,
            Ok(event) => {
                parser.handle(event, &mut scratch).ok()?;
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use std::cell::Cell;

    use super::super::ModelDescription;
    use crate::error::Result;

    thread_local! {
        /// The parts this thread's parser took over.
        pub(super) static TAKEN_OVER: Cell<usize> = const { Cell::new(0) };
    }

    fn taken_over() -> usize {
        TAKEN_OVER.with(Cell::get)
    }

    /// A parse's result as text, with a lookup by name.
    fn outcome(result: Result<ModelDescription>) -> String {
        let lookup = result.as_ref().ok().map(|md| md.variable("b").map(|(i, _)| i));
        format!("{} {lookup:?}", ModelDescription::reading_text(&result))
    }

    const FMI2: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}">
  <CoSimulation modelIdentifier="m"/>
  <TypeDefinitions><SimpleType name="Angle"><Real unit="rad" displayUnit="deg"/></SimpleType></TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0" causality="parameter" variability="fixed"><Real start="1"/></ScalarVariable>
    <!-- <ScalarVariable name="in a comment" valueReference="9"> -->
    <ScalarVariable name="b" valueReference="1" causality="output" description="x &amp; y"><Real declaredType="Angle"/></ScalarVariable>
    <ScalarVariable name="c" valueReference="2" causality="input"><Integer start="3"/><Annotations><Tool name="t"><![CDATA[<ScalarVariable name="cdata">]]></Tool></Annotations></ScalarVariable>
    <ScalarVariable name="d[1]" valueReference="3" causality="output"><Real/></ScalarVariable><ScalarVariable name="d[2]" valueReference="3" causality="output"><Real/></ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs><Unknown index="2" dependencies="3"/><Unknown index="4" dependencies=""/>
      <Unknown index="5"/></Outputs>
    <InitialUnknowns><Unknown index="2"/></InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

    const FMI3: &str = r#"<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{t}">
  <CoSimulation modelIdentifier="m"/>
  <TypeDefinitions><Float64Type name="Angle" unit="rad"/></TypeDefinitions>
  <ModelVariables>
    <UInt64 name="n" valueReference="10" causality="structuralParameter" variability="fixed" start="3"/>
    <Float64 name="b" valueReference="1" causality="output" declaredType="Angle"/>
    <Float64 name="arr" valueReference="2" causality="output"><Dimension valueReference="10"/></Float64>
    <String name="s" valueReference="3" causality="parameter" variability="fixed"><Start value="a b"/><Start value="c"/></String>
    <Int32 name="i" valueReference="4" causality="input" start="1 2"/>
    <Float64 name="big" valueReference="5"><Dimension start="16777216"/></Float64>
  </ModelVariables>
  <ModelStructure><Output valueReference="1" dependencies="4"/><Output valueReference="2"/><InitialUnknown valueReference="1"/></ModelStructure>
</fmiModelDescription>
"#;

    /// Descriptions with something in either half that a reading must notice.
    fn documents() -> Vec<String> {
        let big = r#"<Float64 name="big" valueReference="5"><Dimension start="16777216"/></Float64>"#;
        let five_big = (5..10)
            .map(|vr| big.replace("big\" valueReference=\"5", &format!("big{vr}\" valueReference=\"{vr}")))
            .collect::<String>();
        vec![
            FMI2.to_string(),
            FMI2.replace(r#"name="d[2]""#, r#"name="a""#),
            FMI2.replace(r#"<Real/></ScalarVariable><Scalar"#, r#"<Real/></Scalar><Scalar"#),
            FMI2.replace(r#"<Unknown index="5"/></Outputs>"#, r#"<Unknown index="5"/></Output>"#),
            FMI2.replace(r#"index="4" dependencies="""#, r#"index="9" dependencies="""#),
            FMI2.replace(r#"valueReference="2""#, r#"valueReference="x""#),
            FMI2.replace(r#"<Real/></ScalarVariable><Scalar"#, r#"</ScalarVariable><Scalar"#),
            FMI2.replace("<ModelVariables>", r#"<ModelVariables><Unknown index="1"/>"#),
            FMI2[..FMI2.find("</ModelVariables>").unwrap()].to_string(),
            FMI2.replace("fmiModelDescription", "fmi:fmiModelDescription")
                .replace("ScalarVariable", "fmi:ScalarVariable"),
            FMI3.to_string(),
            FMI3.replace(r#"valueReference="4""#, r#"valueReference="1""#),
            FMI3.replace(big, &five_big),
            FMI3.replace(r#"<Output valueReference="2"/>"#, r#"<Output valueReference="7"/>"#),
            FMI3.replace(r#"<Dimension valueReference="10"/>"#, r#"<Dimension valueReference="11"/>"#),
        ]
    }

    #[test]
    fn a_second_reader_begun_at_any_byte_changes_nothing() {
        for xml in documents() {
            let alone = outcome(ModelDescription::parse(&xml));
            for at in (0..=xml.len()).filter(|&at| xml.is_char_boundary(at)) {
                assert_eq!(outcome(ModelDescription::parse_split_at(&xml, at)), alone, "split at byte {at} of\n{xml}");
            }
        }
    }

    #[test]
    fn a_part_is_taken_over_where_an_element_of_a_list_begins() {
        let taken_over_at = |xml: &str, at: usize| {
            let before = taken_over();
            let _ = ModelDescription::parse_split_at(xml, at);
            taken_over() - before
        };
        let at = |text: &str| FMI2.find(text).unwrap();
        for element in [r#"<ScalarVariable name="b""#, r#"<ScalarVariable name="d[2]""#, r#"<Unknown index="4""#] {
            assert_eq!(taken_over_at(FMI2, at(element)), 1, "{element}");
        }
        // At the line break before an element, too.
        assert_eq!(taken_over_at(FMI2, at(r#"<ScalarVariable name="b""#) - "\n    ".len()), 1);
        assert_eq!(taken_over_at(FMI2, at(r#"<Unknown index="5""#) - "\n      ".len()), 1);
        // Not in a comment or character data, not inside a variable, not in InitialUnknowns.
        for text in [
            r#"<ScalarVariable name="in"#,
            r#"<ScalarVariable name="cdata"#,
            "<Real declaredType",
            r#"<Unknown index="2"/></Init"#,
        ] {
            assert_eq!(taken_over_at(FMI2, at(text)), 0, "{text}");
        }
        let fmi3 = |text: &str| taken_over_at(FMI3, FMI3.find(text).unwrap());
        assert_eq!(fmi3(r#"<String name="s""#), 1);
        assert_eq!(fmi3(r#"<Output valueReference="2""#), 1);
        assert_eq!(fmi3(r#"<Start value="c""#), 0);
    }

    /// A description of `n` FMI 2.0 or 3.0 output variables, listed again as outputs.
    fn wide(fmi3: bool, n: usize) -> String {
        let mut xml = String::new();
        if fmi3 {
            xml.push_str(
                "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"w\" instantiationToken=\"t\">\n<ModelVariables>\n",
            );
            (0..n).for_each(|i| {
                xml.push_str(&format!("<Float64 name=\"y{i}\" valueReference=\"{i}\" causality=\"output\"/>\n"))
            });
            xml.push_str("</ModelVariables>\n<ModelStructure>\n");
            (0..n).for_each(|i| xml.push_str(&format!("<Output valueReference=\"{i}\" dependencies=\"\"/>\n")));
            xml.push_str("</ModelStructure>\n</fmiModelDescription>\n");
        } else {
            xml.push_str("<fmiModelDescription fmiVersion=\"2.0\" modelName=\"w\" guid=\"g\">\n<ModelVariables>\n");
            (0..n).for_each(|i| {
                xml.push_str(&format!("<ScalarVariable name=\"y{i}\" valueReference=\"{i}\" causality=\"output\"><Real/></ScalarVariable>\n"))
            });
            xml.push_str("</ModelVariables>\n<ModelStructure><Outputs>\n");
            (1..=n).for_each(|i| xml.push_str(&format!("<Unknown index=\"{i}\" dependencies=\"\"/>\n")));
            xml.push_str("</Outputs></ModelStructure>\n</fmiModelDescription>\n");
        }
        xml
    }

    #[test]
    fn a_long_description_is_read_on_two_threads_as_on_one() {
        for fmi3 in [false, true] {
            let xml = wide(fmi3, 30_000);
            assert!(xml.len() > 2 * super::SPLIT_ABOVE + 1000);
            let alone = outcome(ModelDescription::parse_split_at(&xml, usize::MAX));
            let before = taken_over();
            let md = ModelDescription::parse(&xml);
            let parts = taken_over() - before;
            assert_eq!(md.as_ref().map(|md| (md.variables.len(), md.outputs.len())).ok(), Some((30_000, 30_000)));
            assert_eq!(outcome(md), alone, "FMI 3.0: {fmi3}");
            let two_cores = std::thread::available_parallelism().is_ok_and(|n| n.get() > 1);
            assert_eq!(parts, if two_cores { 2 } else { 0 }, "variables and outputs, FMI 3.0: {fmi3}");
        }
    }
}
