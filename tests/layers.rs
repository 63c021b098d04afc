//! The library's layers depend one way only (see `ARCHITECTURE.md`).
//!
//! Every top-level module of `src/` belongs to one layer of [`LAYERS`],
//! lowest first. A module may use modules of its own layer and of the
//! layers below it, never of a layer above: this test reads every `.rs`
//! file under `src/` (the library's; `src/main.rs` and `src/cli/` are the
//! binary, which sees only the public API), finds each `crate::…` path in
//! the code (comments and string literals are skipped, so doc links may
//! point anywhere) and `super::…` paths that climb to the crate root, and
//! fails naming the file, the line and the path of every upward one. A new
//! top-level module must be given a layer here, or the test fails.

#![expect(
    clippy::expect_used,
    clippy::panic,
    reason = "a test fails by panicking"
)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The layers, lowest first, and the top-level modules in each.
const LAYERS: &[(&str, &[&str])] = &[
    // xorshift: the tests' generator (cfg(test) only).
    ("base", &["math", "error", "xorshift"]),
    ("geometry", &["geometry"]),
    ("world", &["world"]),
    ("sensor", &["sensor"]),
    ("control", &["control"]),
    ("scenario", &["scenario"]),
    ("sim", &["sim"]),
    ("analysis", &["analysis"]),
    ("front end", &["wasm"]),
];

/// The layer index of a top-level module.
fn rank(module: &str) -> Option<usize> {
    LAYERS
        .iter()
        .position(|(_, modules)| modules.contains(&module))
}

/// The source with comments and the contents of string and character
/// literals blanked (newlines kept, so line numbers stay right).
fn code_only(src: &str) -> String {
    let b = src.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    let blank = |c: u8| if c == b'\n' { b'\n' } else { b' ' };
    while i < b.len() {
        let rest = &b[i..];
        if rest.starts_with(b"//") {
            while i < b.len() && b[i] != b'\n' {
                out.push(b' ');
                i += 1;
            }
        } else if rest.starts_with(b"/*") {
            let mut depth = 0usize;
            while i < b.len() {
                if b[i..].starts_with(b"/*") {
                    depth += 1;
                    out.extend_from_slice(b"  ");
                    i += 2;
                } else if b[i..].starts_with(b"*/") {
                    depth -= 1;
                    out.extend_from_slice(b"  ");
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    out.push(blank(b[i]));
                    i += 1;
                }
            }
        } else if rest.starts_with(b"r\"") || rest.starts_with(b"r#") || rest.starts_with(b"br") {
            // A raw string: r"…", r#"…"#, br"…" (an identifier such as
            // `r#type` or `brand` is left alone when no quote follows).
            let start = if rest[0] == b'b' { 2 } else { 1 };
            let hashes = rest[start..].iter().take_while(|&&c| c == b'#').count();
            if rest.get(start + hashes) != Some(&b'"') {
                out.push(b[i]);
                i += 1;
                continue;
            }
            let close: Vec<u8> = std::iter::once(b'"')
                .chain(std::iter::repeat_n(b'#', hashes))
                .collect();
            let body = i + start + hashes + 1;
            out.extend(std::iter::repeat_n(b' ', body - i));
            i = body;
            while i < b.len() && !b[i..].starts_with(&close) {
                out.push(blank(b[i]));
                i += 1;
            }
            out.extend(std::iter::repeat_n(b' ', close.len().min(b.len() - i)));
            i += close.len();
        } else if rest[0] == b'"' {
            out.push(b' ');
            i += 1;
            while i < b.len() && b[i] != b'"' {
                if b[i] == b'\\' {
                    out.push(b' ');
                    i += 1;
                }
                if i < b.len() {
                    out.push(blank(b[i]));
                    i += 1;
                }
            }
            out.push(b' ');
            i += 1;
        } else if rest[0] == b'\'' {
            // A character literal ('x', '\n', '\u{..}'), or a lifetime.
            let end = if rest.get(1) == Some(&b'\\') {
                rest.iter().skip(2).position(|&c| c == b'\'').map(|p| p + 3)
            } else {
                let len = std::str::from_utf8(&rest[1..])
                    .ok()
                    .and_then(|s| s.chars().next())
                    .map_or(1, char::len_utf8);
                (rest.get(1 + len) == Some(&b'\'')).then_some(len + 2)
            };
            let n = end.unwrap_or(1);
            out.extend(std::iter::repeat_n(b' ', n));
            i += n;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The top-level modules a piece of code names through `crate::`, and
/// through `super::` chains of at least `depth` links (which reach the
/// crate root from a file `depth` modules deep), with their line numbers.
fn references(code: &str, depth: usize) -> Vec<(usize, String)> {
    let mut found = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let mut rest = line;
        while let Some(p) = [rest.find("crate::"), rest.find("super::")]
            .into_iter()
            .flatten()
            .min()
        {
            let before = rest[..p].chars().next_back();
            let mut tail = &rest[p..];
            let mut supers = 0;
            let via_crate = tail.starts_with("crate::");
            if via_crate {
                tail = &tail["crate::".len()..];
            } else {
                while let Some(t) = tail.strip_prefix("super::") {
                    supers += 1;
                    tail = t;
                }
            }
            let is_path_start =
                !before.is_some_and(|c| c.is_alphanumeric() || c == '_' || c == '$');
            if is_path_start && (via_crate || supers >= depth) {
                for name in first_segments(tail) {
                    found.push((n + 1, name));
                }
            }
            rest = &rest[p + if via_crate { 7 } else { 7 * supers.max(1) }..];
        }
    }
    found
}

/// The first path segments of `tail` (what follows `crate::`): one
/// identifier, or each first identifier of a `{a, b::c, …}` group.
fn first_segments(tail: &str) -> Vec<String> {
    let ident = |s: &str| -> String {
        s.chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect()
    };
    let Some(group) = tail.strip_prefix('{') else {
        return vec![ident(tail)];
    };
    let mut names = Vec::new();
    let mut depth = 0usize;
    let mut at_start = true;
    for (i, c) in group.char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => at_start = true,
            c if c.is_whitespace() => {}
            _ if at_start && depth == 0 => {
                names.push(ident(&group[i..]));
                at_start = false;
            }
            _ => at_start = false,
        }
    }
    names
}

/// The top-level module a library file belongs to and how many modules
/// deep the file is (`src/sim.rs`: `sim`, 1; `src/control/munav.rs`:
/// `control`, 2), or `None` for the crate root and the binary.
fn module_of(relative: &Path) -> Option<(String, usize)> {
    let parts: Vec<String> = relative
        .components()
        .map(|c| c.as_os_str().to_string_lossy().into_owned())
        .collect();
    let first = parts.first()?;
    if parts.len() == 1 && (first == "lib.rs" || first == "main.rs") || first == "cli" {
        return None;
    }
    let top = first.trim_end_matches(".rs").to_owned();
    let last = parts.last()?;
    let depth = parts.len() - usize::from(last == "mod.rs");
    Some((top, depth))
}

/// Every upward reference in one file: `(line, referenced module, its
/// layer)`, for a file of top-level module `module` at `depth`.
fn upward(src: &str, module: &str, depth: usize) -> Vec<(usize, String, String)> {
    let Some(own) = rank(module) else {
        return vec![(0, module.to_owned(), "no layer".to_owned())];
    };
    references(&code_only(src), depth)
        .into_iter()
        .filter_map(|(line, name)| {
            let r = rank(&name)?;
            (r > own).then(|| (line, name, LAYERS[r].0.to_owned()))
        })
        .collect()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .map(|e| e.expect("a directory entry").path())
        .collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|x| x == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn every_dependency_points_down_the_layers() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    let mut checked = BTreeMap::new();
    let mut problems = Vec::new();
    for path in &files {
        let relative = path.strip_prefix(&src).expect("under src/");
        let Some((module, depth)) = module_of(relative) else {
            continue;
        };
        let text = std::fs::read_to_string(path).expect("a readable source file");
        for (line, name, layer) in upward(&text, &module, depth) {
            problems.push(format!(
                "src/{}:{line}: `{module}` ({}) uses `{name}` ({layer})",
                relative.display(),
                rank(&module).map_or("no layer", |r| LAYERS[r].0),
            ));
        }
        *checked.entry(module).or_insert(0) += 1;
    }
    assert!(
        problems.is_empty(),
        "upward dependencies (or modules without a layer in tests/layers.rs):\n{}",
        problems.join("\n")
    );
    // Every layer's modules exist, so the table does not go stale.
    for (_, modules) in LAYERS {
        for m in *modules {
            assert!(
                checked.contains_key(*m),
                "no file for module `{m}` under src/"
            );
        }
    }
}

#[test]
fn every_module_declared_in_lib_rs_has_a_layer() {
    let lib = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("src/lib.rs"))
        .expect("src/lib.rs");
    let code = code_only(&lib);
    let declared: Vec<&str> = code
        .lines()
        .filter_map(|l| {
            let l = l.trim();
            let l = l.strip_prefix("pub ").unwrap_or(l);
            l.strip_prefix("mod ")?.strip_suffix(';')
        })
        .collect();
    assert!(declared.contains(&"world"), "lib.rs declares {declared:?}");
    for m in declared {
        assert!(
            rank(m).is_some(),
            "module `{m}` has no layer in tests/layers.rs"
        );
    }
}

/// The checker itself, on known answers: it must see an upward `use`, a
/// grouped one and a `super::` one that climbs to the root, and must not
/// see paths in comments, doc links or strings.
#[test]
fn the_checker_finds_upward_paths_and_ignores_comments_and_strings() {
    let src = r##"
//! Driven by [`crate::sim::Simulation`].
use crate::geometry::Capsule;
use crate::{math, scenario::Scenario};
/* crate::analysis in a block comment */
fn f() -> &'static str { let _c = '"'; "crate::sim::x" }
const R: &str = r#"crate::sim"#;
fn g() { super::control::munav::Params::default(); }
pub(crate) fn h() {}
"##;
    let found = upward(src, "world", 1);
    let names: Vec<(usize, &str)> = found.iter().map(|(l, n, _)| (*l, n.as_str())).collect();
    assert_eq!(names, [(4, "scenario"), (8, "control")]);
    // Two modules deep, one `super::` stays inside the module.
    assert_eq!(upward(src, "world", 2).len(), 1);
    // From the top layer nothing is upward; a module without a layer is reported.
    assert!(upward(src, "wasm", 1).is_empty());
    assert_eq!(upward(src, "nowhere", 1).len(), 1);
}
