//! Share links: the address's hash carries the algorithm, its input and the step.
//!
//! Format: `#<algorithm id>?<key>=<value>&...&step=<k>`, for example
//! `#line.bresenham?from=0,0&to=11,4&step=12`. Keys other than `step` belong to the algorithm's view
//! (see the README for each; every input's [`crate::edit::Edit`] names them). Parsing never
//! panics; anything malformed is an error with a short message.

use crate::edit::{Edit, LinkWriter, shorten};

/// A parsed share link.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Link {
    /// The algorithm id.
    pub id: String,
    /// The view's input parameters, in the order given.
    pub params: Vec<(String, String)>,
    /// The step to show, if given.
    pub step: Option<usize>,
}

/// Longest hash accepted. A link typed by hand is a few dozen characters, but every input the CLI
/// accepts must have a link the app opens (the fuzz targets check it): a fill of 100,000 vertices
/// written with full-precision coordinates is about 4 MB.
const MAX_LEN: usize = 8 << 20;

impl Link {
    /// Parses a hash (with or without the leading `#`). An empty hash is `Ok(None)`.
    pub fn parse(hash: &str) -> Result<Option<Self>, String> {
        let hash = hash.strip_prefix('#').unwrap_or(hash).trim();
        if hash.is_empty() {
            return Ok(None);
        }
        if hash.len() > MAX_LEN {
            return Err(format!(
                "the link is {} characters long, more than {MAX_LEN}",
                hash.len()
            ));
        }
        let decoded = percent_decode(hash)?;
        let (id, query) = decoded.split_once('?').unwrap_or((decoded.as_str(), ""));
        if id.is_empty()
            || !id
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '.' || c == '_' || c == '-')
        {
            return Err(format!("`{}` is not an algorithm id", shorten(id)));
        }
        let mut link = Self {
            id: id.to_owned(),
            ..Self::default()
        };
        for pair in query.split('&').filter(|pair| !pair.is_empty()) {
            let (key, value) = pair
                .split_once('=')
                .ok_or_else(|| format!("`{}` is not a key=value pair", shorten(pair)))?;
            if key == "step" {
                let step = value
                    .parse()
                    .map_err(|_| format!("step `{}` is not a whole number", shorten(value)))?;
                link.step = Some(step);
            } else {
                link.params.push((key.to_owned(), value.to_owned()));
            }
        }
        Ok(Some(link))
    }

    /// Formats the link as a hash, starting with `#`.
    pub fn to_hash(&self) -> String {
        let mut hash = format!("#{}", self.id);
        let mut separator = '?';
        for (key, value) in &self.params {
            hash.push(separator);
            hash.push_str(key);
            hash.push('=');
            hash.push_str(value);
            separator = '&';
        }
        if let Some(step) = self.step {
            hash.push(separator);
            hash.push_str("step=");
            hash.push_str(&step.to_string());
        }
        hash
    }

    /// The link of an input: its parameters in field order, then the step.
    pub fn of(id: &str, input: &mut dyn Edit, step: Option<usize>) -> Self {
        let mut writer = LinkWriter::default();
        input.edit(&mut writer);
        Self {
            id: id.to_owned(),
            params: writer.params,
            step,
        }
    }

    /// The value of `key`, if present.
    pub fn param(&self, key: &str) -> Option<&str> {
        self.params
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    }
}

/// Reads `%XX` escapes (browsers escape some characters when a link is pasted).
fn percent_decode(text: &str) -> Result<String, String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while let Some(&byte) = bytes.get(i) {
        if byte == b'%' {
            let hex = bytes
                .get(i + 1..i + 3)
                .and_then(|h| std::str::from_utf8(h).ok())
                .and_then(|h| u8::from_str_radix(h, 16).ok())
                .ok_or_else(|| "the link has a broken %-escape".to_owned())?;
            out.push(hex);
            i += 3;
        } else {
            out.push(byte);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| "the link is not valid UTF-8".to_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip() {
        let link = Link {
            id: "line.bresenham".to_owned(),
            params: vec![
                ("from".to_owned(), "0,0".to_owned()),
                ("to".to_owned(), "11,-4".to_owned()),
            ],
            step: Some(12),
        };
        let hash = link.to_hash();
        assert_eq!(hash, "#line.bresenham?from=0,0&to=11,-4&step=12");
        assert_eq!(Link::parse(&hash), Ok(Some(link)));
    }

    #[test]
    fn escapes_and_empty_hashes() {
        assert_eq!(Link::parse(""), Ok(None));
        assert_eq!(Link::parse("#"), Ok(None));
        let link = Link::parse("#circle.midpoint?center=1%2C2")
            .expect("parses")
            .expect("a link");
        assert_eq!(link.param("center"), Some("1,2"));
    }

    #[test]
    fn garbage_is_an_error_not_a_panic() {
        for hash in [
            "#%",
            "#%zz",
            "#line.dda?from",
            "#line.dda?step=-1",
            "#line.dda?step=99999999999999999999999",
            "#<script>",
            "#line.dda?%ff%fe=1",
            "#?a=b",
        ] {
            assert!(Link::parse(hash).is_err(), "{hash}");
        }
        // Longer than the 8 MB limit.
        let long = format!("#line.dda?{}", "a=1&".repeat(2_200_000));
        assert!(Link::parse(&long).is_err());
    }
}
