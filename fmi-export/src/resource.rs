//! Where the unpacked `resources/` folder is: FMI 2.0 passes a `file:` URI, FMI 3.0 a native
//! path (with or without a trailing separator).

use std::fmt;
use std::path::PathBuf;

/// Why an FMI 2.0 resource location was refused (each holds the location).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ResourceError {
    /// Not a `file:` URI.
    NotFileUri(String),
    /// A `file://host/...` URI naming another host (the URI, the host).
    OtherHost(String, String),
    /// Not an absolute path.
    NotAbsolute(String),
    /// A `%` not followed by two hexadecimal digits.
    BadPercentEncoding(String),
    /// The decoded bytes are not UTF-8.
    NotUtf8(String),
}

impl fmt::Display for ResourceError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ResourceError::NotFileUri(uri) => write!(f, "resource location '{uri}' is not a file: URI"),
            ResourceError::OtherHost(uri, host) => write!(f, "resource location '{uri}' names another host '{host}'"),
            ResourceError::NotAbsolute(uri) => write!(f, "resource location '{uri}' is not an absolute path"),
            ResourceError::BadPercentEncoding(text) => write!(f, "bad percent-encoding in '{text}'"),
            ResourceError::NotUtf8(text) => write!(f, "'{text}' does not decode to UTF-8"),
        }
    }
}

impl std::error::Error for ResourceError {}

/// Parses an FMI 2.0 `fmuResourceLocation`: `file:///abs/dir`, `file:/abs/dir`,
/// `file://localhost/abs/dir`, with percent-encoding. Other schemes give an error.
pub fn from_file_uri(uri: &str) -> Result<PathBuf, ResourceError> {
    let rest = uri.strip_prefix("file:").ok_or_else(|| ResourceError::NotFileUri(uri.to_string()))?;
    let path = if let Some(authority_and_path) = rest.strip_prefix("//") {
        // file://host/path: only an empty host or localhost names this machine.
        let slash = authority_and_path.find('/').unwrap_or(authority_and_path.len());
        let (host, path) = authority_and_path.split_at(slash);
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return Err(ResourceError::OtherHost(uri.to_string(), host.to_string()));
        }
        path
    } else {
        rest
    };
    if !path.starts_with('/') {
        return Err(ResourceError::NotAbsolute(uri.to_string()));
    }
    Ok(PathBuf::from(percent_decode(path)?))
}

/// Parses an FMI 3.0 `resourcePath`: a native absolute path; a trailing separator is optional.
pub fn from_native_path(path: &str) -> PathBuf {
    let trimmed = path.trim_end_matches('/');
    PathBuf::from(if trimmed.is_empty() { path } else { trimmed })
}

fn percent_decode(text: &str) -> Result<String, ResourceError> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| ResourceError::BadPercentEncoding(text.to_string()))?;
            out.push(hex);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| ResourceError::NotUtf8(text.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_uris_in_their_common_spellings() {
        let expected = PathBuf::from("/tmp/fmu dir/resources/");
        assert_eq!(from_file_uri("file:///tmp/fmu%20dir/resources/").unwrap(), expected);
        assert_eq!(from_file_uri("file:/tmp/fmu%20dir/resources/").unwrap(), expected);
        assert_eq!(from_file_uri("file://localhost/tmp/fmu%20dir/resources/").unwrap(), expected);
        assert_eq!(from_file_uri("file:///a/%C3%A9").unwrap(), PathBuf::from("/a/é"));
    }

    #[test]
    fn bad_uris_are_refused() {
        assert!(from_file_uri("http://example.org/x").is_err());
        assert!(from_file_uri("file://otherhost/x").is_err());
        assert!(from_file_uri("file:relative/x").is_err());
        assert!(from_file_uri("file:///bad%2").is_err());
        assert!(from_file_uri("file:///bad%zz").is_err());
    }

    #[test]
    fn native_paths_with_or_without_trailing_slash() {
        assert_eq!(from_native_path("/x/resources/"), PathBuf::from("/x/resources"));
        assert_eq!(from_native_path("/x/resources"), PathBuf::from("/x/resources"));
        assert_eq!(from_native_path("/"), PathBuf::from("/"));
    }
}
