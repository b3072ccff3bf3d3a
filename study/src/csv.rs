//! The CSV dialect of the results (RFC 4180), the recorder's: a field is quoted when it holds
//! a comma, a quote, a line break or surrounding spaces; quotes inside are doubled.

pub use quadfmi_master::recorder::quote;

/// The records of a CSV text, each a list of fields, with the line each starts on.
pub fn records(text: &str) -> Result<Vec<(usize, Vec<String>)>, String> {
    let (records, open) = scan(text);
    if let Some(start) = open {
        return Err(format!("line {start}: a quoted field does not end"));
    }
    Ok(records.into_iter().map(|(line, fields, _)| (line, fields)).collect())
}

/// The records of a CSV text that may have been cut while it was written (a journal after a
/// power loss): those that end with a line break, and the line on which a last record that
/// does not (it was cut short) starts, if there is one.
pub fn complete_records(text: &str) -> (Vec<(usize, Vec<String>)>, Option<usize>) {
    let (mut records, open) = scan(text);
    let mut torn = open;
    if records.last().is_some_and(|(_, _, ended)| !ended) {
        torn = records.pop().map(|(line, _, _)| line);
    }
    (records.into_iter().map(|(line, fields, _)| (line, fields)).collect(), torn)
}

/// The records, each with its first line and whether a line break ended it, and the first
/// line of a last record whose quoted field does not end.
#[allow(clippy::type_complexity)]
fn scan(text: &str) -> (Vec<(usize, Vec<String>, bool)>, Option<usize>) {
    let mut out = Vec::new();
    let mut chars = text.chars().peekable();
    let mut line = 1;
    while chars.peek().is_some() {
        let start = line;
        let mut fields = Vec::new();
        let mut field = String::new();
        let mut quoted = false;
        loop {
            match chars.next() {
                None => {
                    if quoted {
                        return (out, Some(start));
                    }
                    fields.push(std::mem::take(&mut field));
                    out.push((start, fields, false));
                    break;
                }
                Some('"') if quoted => {
                    if chars.peek() == Some(&'"') {
                        chars.next();
                        field.push('"');
                    } else {
                        quoted = false;
                    }
                }
                Some('"') if field.is_empty() => quoted = true,
                Some(c) if quoted => {
                    if c == '\n' {
                        line += 1;
                    }
                    field.push(c);
                }
                Some(',') => fields.push(std::mem::take(&mut field)),
                Some('\r') if chars.peek() == Some(&'\n') => {}
                Some('\n') => {
                    line += 1;
                    fields.push(std::mem::take(&mut field));
                    out.push((start, fields, true));
                    break;
                }
                Some(c) => field.push(c),
            }
        }
    }
    (out, None)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quoted_fields_round_trip() {
        let fields = ["plain", "a, b", "say \"hi\"", "two\nlines", " padded", ""];
        let line: Vec<String> = fields.iter().map(|f| quote(f).into_owned()).collect();
        let text = format!("{}\nx,y\n", line.join(","));
        let parsed = records(&text).unwrap();
        assert_eq!(parsed[0].1, fields);
        assert_eq!(parsed[1], (3, vec!["x".to_string(), "y".to_string()]));
    }

    #[test]
    fn a_record_cut_short_is_told_apart() {
        let whole = "case,x\n0,1\n1,\"two\nlines\"\n";
        assert_eq!(complete_records(whole), (records(whole).unwrap(), None));
        // Cut in a plain field, in a quoted one, right after a line break inside quotes.
        for (cut, torn) in
            [("case,x\n0,1\n1,\"tw", Some(3)), ("case,x\n0,1\n1,\"two\n", Some(3)), ("case,x\n0,", Some(2))]
        {
            let (kept, at) = complete_records(cut);
            assert_eq!(at, torn, "{cut:?}");
            assert_eq!(kept.len() + 1, if torn == Some(3) { 3 } else { 2 }, "{cut:?}");
        }
        assert!(records("a\n\"b").unwrap_err().contains("line 2"));
    }
}
