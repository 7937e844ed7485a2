//! `file:` URIs as passed in `fmuResourceLocation` (RFC 8089) and accepted for file parameters.

use std::path::PathBuf;

/// Converts `file:///a/b%20c`, `file://localhost/a`, `file:/a` to a path; `None` for other schemes
/// or malformed percent escapes.
pub fn file_uri_to_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // Authority: empty or "localhost"; anything else is a remote host we cannot open.
        let slash = after.find('/')?;
        let host = &after[..slash];
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        &after[slash..]
    } else {
        rest
    };
    if !path.starts_with('/') {
        return None;
    }
    percent_decode(path).map(PathBuf::from)
}

fn percent_decode(s: &str) -> Option<String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = s.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn accepted_forms() {
        let p = |s| file_uri_to_path(s).map(|p| p.to_string_lossy().into_owned());
        assert_eq!(p("file:///tmp/a%20b/res").as_deref(), Some("/tmp/a b/res"));
        assert_eq!(p("file://localhost/tmp/x").as_deref(), Some("/tmp/x"));
        assert_eq!(p("file:/tmp/x/").as_deref(), Some("/tmp/x/"));
        assert_eq!(p("http://host/x"), None);
        assert_eq!(p("file://remote/x"), None);
        assert_eq!(p("file:///bad%zz"), None);
        assert_eq!(p("file:relative"), None);
    }
}
