//! A scenario refusal's number as the file writes it: the reader quotes
//! the value it read (`"version": 18446744073709551617` was quoted as
//! `1.8446744073709552e19`, `"dt": 1e-400` as `got 0`), which is the
//! number as JavaScript reads it too, but not what the user wrote and can
//! search the file for. Native only: the page's text is parsed by
//! `JSON.parse` before the wasm module sees it.

use munav::error::{MAX_QUOTED_CHARS, Number, first_chars, quote_key};

/// Deepest nesting scanned; serde_json parses no deeper (a text that did
/// not parse is not scanned past it: one level per `[` of its bytes).
const MAX_DEPTH: usize = 128;

/// `message`, a refusal of the scenario `text` that starts with a field's
/// path (`seed: …`, `malformed scenario: version: …`), with the number it
/// quotes for that field written as in `text` when the two differ. Any
/// other message, or one whose field is not a number in `text`, is
/// returned as it is.
pub fn as_written(text: &str, message: &str) -> String {
    rewritten(text, message).unwrap_or_else(|| message.to_owned())
}

fn rewritten(text: &str, message: &str) -> Option<String> {
    let prefix = "malformed scenario: ";
    let body_at = if message.starts_with(prefix) {
        prefix.len()
    } else {
        0
    };
    let body = message.get(body_at..)?;
    let (path, _) = body.split_once(": ")?;
    let literal = number_at(text, path)?;
    let value: f64 = literal.parse().ok()?;
    // As the reader shows it: JavaScript's numbers, where −0 is 0.
    let shown = Number(if value == 0.0 { 0.0 } else { value }).to_string();
    if shown == literal {
        return None;
    }
    // The last `got X` or `version X` after the path (`(got 0)`, `version
    // 2 (expected 1)`), not a bound (`must be > 0`).
    let from = body_at + path.len();
    let tail = message.get(from..)?;
    let at = tail.rmatch_indices(&shown).map(|(i, _)| i).find(|&i| {
        let after = tail[i + shown.len()..].chars().next();
        let before = &tail[..i];
        (before.ends_with("got ") || before.ends_with("version "))
            && matches!(after, None | Some(')' | ' ' | ','))
    })?;
    let cut = first_chars(literal, MAX_QUOTED_CHARS);
    let quoted = if cut.len() < literal.len() {
        format!("{cut}…")
    } else {
        cut.to_owned()
    };
    let at = from + at;
    Some(format!(
        "{}{quoted}{}",
        &message[..at],
        &message[at + shown.len()..]
    ))
}

/// The text of the number at the JSON path `want` (`seed`,
/// `obstacles[0].center[1]`, keys as [`quote_key`] writes them) in the
/// JSON `text`, or `None` when that path is not a number there (or the
/// text is not JSON up to it).
pub fn number_at<'t>(text: &'t str, want: &str) -> Option<&'t str> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut scan = Scan {
        text,
        at: 0,
        path: String::new(),
        want,
    };
    scan.value(0)?
}

/// A pass over a JSON text that keeps the path of the value being read.
struct Scan<'t, 'w> {
    text: &'t str,
    at: usize,
    path: String,
    want: &'w str,
}

impl<'t> Scan<'t, '_> {
    fn peek(&self) -> Option<u8> {
        self.text.as_bytes().get(self.at).copied()
    }

    fn space(&mut self) {
        while matches!(self.peek(), Some(b' ' | b'\t' | b'\n' | b'\r')) {
            self.at += 1;
        }
    }

    /// A string from its opening quote, quotes included.
    fn string(&mut self) -> Option<&'t str> {
        let start = self.at;
        self.at += 1;
        loop {
            match self.peek()? {
                b'\\' => self.at += 2,
                b'"' => {
                    self.at += 1;
                    return self.text.get(start..self.at);
                }
                _ => self.at += 1,
            }
        }
    }

    /// Past the `{` or `[` at the cursor and the space after it: whether
    /// the object or array is empty (its `close` is next, and passed too).
    fn opened_empty(&mut self, close: u8) -> bool {
        self.at += 1;
        self.space();
        let empty = self.peek() == Some(close);
        if empty {
            self.at += 1;
        }
        empty
    }

    /// After a member of an object or array, past the space and the `,`
    /// (`Some(true)`: another member follows) or the closing `close`
    /// (`Some(false)`); `None` for anything else (not JSON).
    fn after_member(&mut self, close: u8) -> Option<bool> {
        self.space();
        let next = self.peek()?;
        self.at += 1;
        match next {
            b',' => Some(true),
            c if c == close => Some(false),
            _ => None,
        }
    }

    /// Reads one value: `Some(Some(number))` when the wanted number is
    /// found in it, `Some(None)` when it is not there, `None` when the text
    /// is not JSON.
    fn value(&mut self, depth: usize) -> Option<Option<&'t str>> {
        if depth > MAX_DEPTH {
            return None;
        }
        self.space();
        match self.peek()? {
            b'{' => {
                if self.opened_empty(b'}') {
                    return Some(None);
                }
                loop {
                    self.space();
                    let raw = self.string()?;
                    let key: String = if raw.contains('\\') {
                        serde_json::from_str(raw).ok()?
                    } else {
                        raw.get(1..raw.len() - 1)?.to_owned()
                    };
                    self.space();
                    if self.peek()? != b':' {
                        return None;
                    }
                    self.at += 1;
                    let len = self.path.len();
                    if len > 0 {
                        self.path.push('.');
                    }
                    self.path.push_str(&quote_key(&key));
                    if let Some(found) = self.value(depth + 1)? {
                        return Some(Some(found));
                    }
                    self.path.truncate(len);
                    if !self.after_member(b'}')? {
                        return Some(None);
                    }
                }
            }
            b'[' => {
                if self.opened_empty(b']') {
                    return Some(None);
                }
                for i in 0_usize.. {
                    let len = self.path.len();
                    self.path.push_str(&format!("[{i}]"));
                    if let Some(found) = self.value(depth + 1)? {
                        return Some(Some(found));
                    }
                    self.path.truncate(len);
                    if !self.after_member(b']')? {
                        return Some(None);
                    }
                }
                None
            }
            b'"' => self.string().map(|_| None),
            b'-' | b'0'..=b'9' => {
                let start = self.at;
                while matches!(
                    self.peek(),
                    Some(b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E')
                ) {
                    self.at += 1;
                }
                let literal = self.text.get(start..self.at)?;
                Some((self.path == self.want).then_some(literal))
            }
            b't' | b'f' | b'n' => {
                while self.peek().is_some_and(|b| b.is_ascii_lowercase()) {
                    self.at += 1;
                }
                Some(None)
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{as_written, number_at};

    #[test]
    fn numbers_are_found_by_their_path() {
        let text = "\u{feff}{\"a\": [1, {\"b\\u0063\": -2.50e1, \"s\": \"x\\\"]}\"}], \"t\": true, \"n\": null, \"c\": 7}";
        assert_eq!(number_at(text, "a[0]"), Some("1"));
        assert_eq!(number_at(text, "a[1].bc"), Some("-2.50e1"));
        assert_eq!(number_at(text, "c"), Some("7"));
        for missing in ["a", "a[1]", "a[1].s", "t", "n", "d", "a[2]", ""] {
            assert_eq!(number_at(text, missing), None, "{missing}");
        }
        assert_eq!(number_at("[[[[1", "[0][0][0][0]"), Some("1"));
        // Deeper than serde_json reads, or not JSON: nothing, and no stack
        // overflow.
        let deep = "[".repeat(1_000_000);
        assert_eq!(number_at(&deep, "[0]"), None);
        assert_eq!(number_at("{\"a\" 1}", "a"), None);
    }

    #[test]
    fn a_refusal_quotes_the_number_as_written() {
        let text = r#"{"version": 18446744073709551617, "dt": 1e-400, "seed": 5.0, "r": 1.5}"#;
        assert_eq!(
            as_written(
                text,
                "malformed scenario: version: unsupported scenario version 1.8446744073709552e19 (expected 1)"
            ),
            "malformed scenario: version: unsupported scenario version 18446744073709551617 (expected 1)"
        );
        assert_eq!(
            as_written(text, "dt: must be > 0 (got 0)"),
            "dt: must be > 0 (got 1e-400)"
        );
        // The same number written the same way, a message without the
        // number, or another field: unchanged.
        for same in [
            "r: must be ≤ 1 (got 1.5)",
            "dt: must be > 0 (got 10)",
            "dt: must be ≥ 0 or 0 (got 10)",
            "dt: must be finite",
            "start: outside the bounds",
            "missing field `start`",
        ] {
            assert_eq!(as_written(text, same), same);
        }
        assert_eq!(
            as_written(text, "seed: must be odd (got 5)"),
            "seed: must be odd (got 5.0)"
        );
        assert_eq!(
            as_written(text, "dt: must be > 0 (got 0) or 0"),
            "dt: must be > 0 (got 1e-400) or 0"
        );
        let long = format!("{{\"seed\": 1{}}}", "0".repeat(300));
        let said = as_written(&long, "seed: must be a whole number (got 1e300)");
        assert!(said.ends_with("0000…)"), "{said}");
        assert!(said.len() < 120, "{said}");
    }
}
