//! The page's data as text: JSON strings and numbers, and columns of doubles as base64 of their
//! little-endian bytes (every bit kept, NaN included, at 10.7 characters a value, where the
//! shortest decimal text of a noisy double takes 18 or more).

use std::fmt::Write;

const ALPHABET: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

/// Appends the standard base64 (with padding) of `bytes`.
pub fn base64(out: &mut String, bytes: &[u8]) {
    out.reserve(bytes.len().div_ceil(3) * 4);
    for chunk in bytes.chunks(3) {
        let b = [chunk[0], *chunk.get(1).unwrap_or(&0), *chunk.get(2).unwrap_or(&0)];
        let n = (u32::from(b[0]) << 16) | (u32::from(b[1]) << 8) | u32::from(b[2]);
        for i in 0..4 {
            if i <= chunk.len() {
                out.push(ALPHABET[(n >> (18 - 6 * i) & 63) as usize] as char);
            } else {
                out.push('=');
            }
        }
    }
}

/// Appends the base64 of `values` as little-endian doubles (a JavaScript `Float64Array` on
/// every current browser's platform).
pub fn doubles(out: &mut String, values: &[f64]) {
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
    base64(out, &bytes);
}

/// Appends `text` as a JSON string that is also safe inside an HTML `<script>` element (`<`
/// is escaped, so no `</script>` can end it early).
pub fn string(out: &mut String, text: &str) {
    out.push('"');
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            '<' | '>' | '&' | '\u{2028}' | '\u{2029}' => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
}

/// Appends `value` as a JSON number, `null` when it is not finite.
pub fn number(out: &mut String, value: f64) {
    if value.is_finite() {
        let _ = write!(out, "{value:?}");
    } else {
        out.push_str("null");
    }
}

/// Escapes `text` for HTML element content and attribute values.
pub fn html(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_is_rfc_4648() {
        // RFC 4648 section 10 test vectors.
        for (input, expected) in
            [("", ""), ("f", "Zg=="), ("fo", "Zm8="), ("foo", "Zm9v"), ("foob", "Zm9vYg=="), ("foobar", "Zm9vYmFy")]
        {
            let mut out = String::new();
            base64(&mut out, input.as_bytes());
            assert_eq!(out, expected);
        }
    }

    #[test]
    fn strings_cannot_end_their_script_element() {
        let mut out = String::new();
        string(&mut out, "a\"b\\</script>\n\u{1}é");
        assert_eq!(out, r#""a\"b\\\u003c/script\u003e\n\u0001é""#);
        let mut out = String::new();
        for v in [1.0, 0.1, -1e300, f64::NAN, f64::INFINITY] {
            number(&mut out, v);
            out.push(' ');
        }
        assert_eq!(out, "1.0 0.1 -1e300 null null ");
    }
}
