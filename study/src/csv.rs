//! The CSV dialect of the results (RFC 4180), the recorder's: a field is quoted when it holds
//! a comma, a quote, a line break or surrounding spaces; quotes inside are doubled.

pub use quadfmi_orchestrator::recorder::quote;

/// The records of a CSV text, each a list of fields, with the line each starts on.
pub fn records(text: &str) -> Result<Vec<(usize, Vec<String>)>, String> {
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
                        return Err(format!("line {start}: a quoted field does not end"));
                    }
                    fields.push(std::mem::take(&mut field));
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
                    break;
                }
                Some(c) => field.push(c),
            }
        }
        out.push((start, fields));
    }
    Ok(out)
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
}
