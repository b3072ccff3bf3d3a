//! What an importer brings: logging callbacks that record every message, the XML parsed back
//! into a small tree (with quick-xml), and value references looked up by name in it.

use std::collections::HashMap;
use std::ffi::{c_char, c_int, c_void, CStr, CString};
use std::sync::Mutex;

use quadfmi_fmi_export::fmi2::Fmi2CallbackFunctions;
use quadfmi_fmi_export::logger::Fmi2Logger;

/// One logged message.
#[derive(Clone, Debug)]
pub struct Entry {
    pub status: c_int,
    pub category: String,
    pub message: String,
}

/// Messages received through one instance's environment pointer.
#[derive(Default)]
pub struct Log {
    entries: Mutex<Vec<Entry>>,
}

impl Log {
    pub fn new() -> Box<Log> {
        Box::default()
    }

    pub fn env(&self) -> *mut c_void {
        self as *const Log as *mut c_void
    }

    pub fn entries(&self) -> Vec<Entry> {
        self.entries.lock().unwrap().clone()
    }

    /// True if some message contains every one of `parts`.
    pub fn has(&self, parts: &[&str]) -> bool {
        self.entries().iter().any(|e| parts.iter().all(|p| e.message.contains(p)))
    }

    pub fn clear(&self) {
        self.entries.lock().unwrap().clear();
    }

    fn push(&self, status: c_int, category: *const c_char, message: *const c_char) {
        let text = |p: *const c_char| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned();
        self.entries.lock().unwrap().push(Entry { status, category: text(category), message: text(message) });
    }
}

/// An FMI 2.0 logger. Rust cannot define C-variadic functions, so this one takes the single
/// argument the layer always passes after its "%s" format; on x86-64 that is how a variadic
/// call with one pointer argument arrives.
unsafe extern "C" fn fmi2_logger(
    env: *mut c_void,
    instance_name: *const c_char,
    status: c_int,
    category: *const c_char,
    format: *const c_char,
    argument: *const c_char,
) {
    let log = unsafe { &*(env as *const Log) };
    assert!(!instance_name.is_null());
    assert_eq!(unsafe { CStr::from_ptr(format) }, c"%s");
    log.push(status, category, argument);
}

pub fn fmi2_callbacks(log: &Log) -> Fmi2CallbackFunctions {
    type Fixed = unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char, *const c_char);
    // SAFETY: same ABI for the arguments the layer passes (see fmi2_logger).
    let logger = unsafe { std::mem::transmute::<Fixed, Fmi2Logger>(fmi2_logger as Fixed) };
    Fmi2CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log.env(),
    }
}

/// An FMI 3.0 logger; a null environment is recorded in [`NULL_ENV_LOG`].
pub unsafe extern "C" fn fmi3_logger(env: *mut c_void, status: c_int, category: *const c_char, message: *const c_char) {
    let log: &Log = if env.is_null() { &NULL_ENV_LOG } else { unsafe { &*(env as *const Log) } };
    log.push(status, category, message);
}

/// Messages logged with a null instance environment.
pub static NULL_ENV_LOG: Log = Log { entries: Mutex::new(Vec::new()) };

pub fn cstr(text: &str) -> CString {
    CString::new(text).unwrap()
}

/// A parsed XML element.
#[derive(Clone, Debug)]
pub struct Node {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Node>,
}

impl Node {
    pub fn attr(&self, key: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == key).map(|(_, v)| v.as_str())
    }

    pub fn child(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }

    pub fn all(&self, name: &str) -> Vec<&Node> {
        self.children.iter().filter(|c| c.name == name).collect()
    }
}

/// Parses a document, failing on anything that is not well-formed.
pub fn parse(xml: &str) -> Node {
    use quick_xml::events::Event;
    let mut reader = quick_xml::Reader::from_str(xml);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Node> = vec![Node { name: "#document".into(), attrs: vec![], children: vec![] }];
    loop {
        let event = reader.read_event().expect("well-formed XML");
        let open = |e: &quick_xml::events::BytesStart| Node {
            name: e.name().as_ref().to_string(),
            attrs: e
                .attributes()
                .map(|a| {
                    let a = a.expect("well-formed attribute");
                    let value = a.normalized_value(quick_xml::XmlVersion::Implicit1_0).unwrap();
                    (a.key.as_ref().to_string(), value.into_owned())
                })
                .collect(),
            children: vec![],
        };
        match event {
            Event::Start(e) => stack.push(open(&e)),
            Event::Empty(e) => {
                let node = open(&e);
                stack.last_mut().unwrap().children.push(node);
            }
            Event::End(_) => {
                let node = stack.pop().unwrap();
                stack.last_mut().unwrap().children.push(node);
            }
            Event::Eof => break,
            _ => {}
        }
    }
    assert_eq!(stack.len(), 1, "unclosed elements");
    let mut document = stack.pop().unwrap();
    assert_eq!(document.children.len(), 1, "one root element");
    document.children.pop().unwrap()
}

/// name -> valueReference of every model variable in a parsed description.
pub fn value_refs(root: &Node) -> HashMap<String, u32> {
    root.child("ModelVariables")
        .expect("ModelVariables")
        .children
        .iter()
        .map(|v| (v.attr("name").unwrap().to_string(), v.attr("valueReference").unwrap().parse().unwrap()))
        .collect()
}
