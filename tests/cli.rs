//! The `munav` command-line tool, run as a separate process.

#![expect(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "a test fails by panicking"
)]

use std::io::Write;
use std::process::{Command, Output, Stdio};

use munav::Scenario;

fn munav(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the munav binary starts");
    if let Some(mut pipe) = child.stdin.take() {
        if let Some(text) = stdin {
            // The tool may refuse its arguments before reading its input
            // and close the pipe: that is not the test's concern.
            let _ = pipe.write_all(text.as_bytes());
        }
    }
    child.wait_with_output().expect("munav finishes")
}

/// `munav ARGS > /dev/full` (standard input empty); `None` on a system
/// without /dev/full.
fn onto_full_stdout(args: &[&str]) -> Option<Output> {
    let full = std::fs::OpenOptions::new()
        .write(true)
        .open("/dev/full")
        .ok()?;
    let o = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(full)
        .output()
        .expect("munav finishes");
    Some(o)
}

/// `munav ARGS` whose standard output's reader has gone (`| head -1`):
/// the pipe's reading end closed once it starts.
fn onto_closed_stdout(args: &[&str]) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the munav binary starts");
    drop(child.stdout.take());
    child.wait_with_output().expect("munav finishes")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Exit status 2, nothing on stdout, one line on stderr naming `needle`.
fn assert_refused(o: &Output, needle: &str) {
    assert_eq!(o.status.code(), Some(2), "stderr: {}", stderr(o));
    assert!(o.stdout.is_empty(), "stdout: {}", stdout(o));
    let err = stderr(o);
    assert_eq!(err.trim_end().lines().count(), 1, "stderr: {err}");
    assert!(err.contains(needle), "{needle:?} not in {err:?}");
}

#[test]
fn presets_lists_every_family_with_defaults() {
    let o = munav(&["presets"], None);
    assert!(o.status.success());
    let text = stdout(&o);
    let names: Vec<&str> = text.lines().filter_map(|l| l.split(' ').next()).collect();
    assert_eq!(names, munav::scenario::presets::ALL_NAMES);
    let blocks = text.lines().next().unwrap_or_default();
    assert_eq!(blocks, "blocks n=3 d=3 angle=0");
}

#[test]
fn presets_name_describes_one_family_and_its_parameters() {
    let o = munav(&["presets", "spirals"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    let mut lines = text.lines();
    let head = lines.next().unwrap_or_default();
    assert!(head.starts_with("spirals: Fig. 16"), "{head}");
    let family = munav::scenario::presets::presets()
        .iter()
        .find(|p| p.name == "spirals")
        .expect("the spirals family");
    let rest: Vec<&str> = lines.collect();
    assert_eq!(rest.len(), family.params.len(), "{text}");
    for (line, spec) in rest.iter().zip(family.params) {
        let key = format!("{}={}", spec.name, spec.default);
        assert!(line.trim_start().starts_with(&key), "{line}");
        assert!(
            line.contains(&format!("in [{}, {}]: {}", spec.min, spec.max, spec.doc)),
            "{line}"
        );
    }
    assert_refused(
        &munav(&["presets", "spiral"], None),
        "similar value exists: 'spirals'",
    );
}

#[test]
fn help_lists_every_command_and_each_has_its_own_help() {
    let o = munav(&["help"], None);
    assert!(o.status.success());
    for command in [
        "presets",
        "preset",
        "run",
        "bench",
        "experiments",
        "completions",
        "import",
        "validate",
        "scen",
    ] {
        assert!(stdout(&o).contains(&format!("\n  {command} ")), "{command}");
        let o = munav(&[command, "--help"], None);
        assert!(o.status.success(), "{command}: {}", stderr(&o));
        assert!(
            stdout(&o).contains(&format!("Usage: munav {command}")),
            "{command}: {}",
            stdout(&o)
        );
    }
    let run = stdout(&munav(&["help", "run"], None));
    for needle in ["<FILE|->", "--algo <ALGO>", "--max-steps <N>", "--json"] {
        assert!(run.contains(needle), "{needle}: {run}");
    }
}

#[test]
fn help_with_an_unknown_word_is_refused() {
    assert_refused(&munav(&["help", "x"], None), "'x'");
}

#[test]
fn version_prints_the_crate_version() {
    let o = munav(&["--version"], None);
    assert!(o.status.success());
    assert_eq!(
        stdout(&o).trim_end(),
        format!("munav {}", env!("CARGO_PKG_VERSION"))
    );
}

#[test]
fn typos_get_a_suggestion_on_one_line() {
    assert_refused(&munav(&["presest"], None), "'presets'");
    assert_refused(&munav(&["preset", "spiral"], None), "'spirals'");
    assert_refused(
        &munav(&["run", "-", "--algo", "bug2-lef"], Some("")),
        "'bug2-left'",
    );
}

#[test]
fn completions_for_bash_name_every_command() {
    let o = munav(&["completions", "bash"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let script = stdout(&o);
    assert!(script.contains("complete -F _munav"), "{script}");
    for command in ["presets", "preset", "run", "bench", "experiments"] {
        assert!(script.contains(command), "{command}");
    }
    assert_refused(&munav(&["completions", "tcsh"], None), "tcsh");
}

#[cfg(unix)]
#[test]
fn non_utf8_arguments_are_refused_on_one_line() {
    use std::ffi::OsStr;
    use std::os::unix::ffi::OsStrExt;
    let bad = OsStr::from_bytes(b"\xff\xfe");
    for args in [
        vec![bad],
        vec![OsStr::new("preset"), bad],
        vec![
            OsStr::new("preset"),
            OsStr::new("rooms"),
            OsStr::new("--set"),
            bad,
        ],
        vec![
            OsStr::new("run"),
            OsStr::new("-"),
            OsStr::new("--algo"),
            bad,
        ],
        vec![
            OsStr::new("run"),
            bad,
            OsStr::new("--algo"),
            OsStr::new("apf"),
        ],
    ] {
        let o = Command::new(env!("CARGO_BIN_EXE_munav"))
            .args(&args)
            .stdin(Stdio::null())
            .output()
            .expect("munav runs");
        assert_refused(&o, "munav: ");
    }
}

#[test]
fn quoted_input_stays_on_one_line() {
    assert_refused(&munav(&["preset", "a\nb"], None), "a");
    assert_refused(
        &munav(&["run", "no\nsuch\nfile", "--algo", "apf"], None),
        "no\\nsuch",
    );
}

#[test]
fn preset_prints_a_valid_scenario() {
    for name in munav::scenario::presets::ALL_NAMES {
        let o = munav(&["preset", name], None);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let s = Scenario::from_json(&stdout(&o)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(s, munav::scenario::presets::default_scenario(name).unwrap());
    }
}

#[test]
fn preset_set_changes_parameters() {
    let o = munav(&["preset", "rooms", "--set", "n=3", "--set=d=5"], None);
    assert!(o.status.success(), "{}", stderr(&o));
    let s = Scenario::from_json(&stdout(&o)).unwrap();
    let expected =
        munav::scenario::presets::generate("rooms", &[("n".into(), 3.0), ("d".into(), 5.0)]);
    assert_eq!(s, expected.unwrap());
}

#[test]
fn preset_refuses_unknown_keys_names_and_values() {
    assert_refused(
        &munav(&["preset", "rooms", "--set", "doors=2"], None),
        "doors",
    );
    assert_refused(
        &munav(&["preset", "rooms", "--set", "n=99"], None),
        "rooms.n",
    );
    assert_refused(&munav(&["preset", "rooms", "--set", "n=two"], None), "n");
    assert_refused(
        &munav(&["preset", "rooms", "--set", "n"], None),
        "key=value",
    );
    assert_refused(&munav(&["preset", "castle"], None), "castle");
    assert_refused(&munav(&["preset"], None), "NAME");
    // A parameter given twice is refused, not the last one silently taken.
    assert_refused(
        &munav(
            &["preset", "maze", "--set", "cols=5", "--set", "cols=6"],
            None,
        ),
        "--set: cols is given twice (cols=5, then cols=6)",
    );
}

/// A whole number past 2⁵³ is quoted as the user wrote it, not as the
/// f64 it rounds to (`9007199254740993` was quoted back as `…992`).
#[test]
fn preset_quotes_a_big_whole_number_exactly() {
    for (name, set, message) in [
        (
            "maze",
            "seed=9007199254740993",
            "munav: preset: maze.seed: 9007199254740993 is out of range [0, 4294967295]",
        ),
        (
            "random",
            "seed=-9007199254740993",
            "munav: preset: random.seed: -9007199254740993 is out of range [0, 4294967295]",
        ),
        (
            "empty",
            "distance=123456789012345678901234567890123456789012345",
            "munav: preset: empty.distance: 123456789012345678901234567890123456789012345 is out of range [1, 40]",
        ),
    ] {
        let o = munav(&["preset", name, "--set", set], None);
        assert_refused(&o, message);
    }
    assert_refused(
        &munav(
            &[
                "preset",
                "maze",
                "--set",
                "seed=9007199254740993",
                "--set",
                "seed=9007199254740995",
            ],
            None,
        ),
        "--set: seed is given twice (seed=9007199254740993, then seed=9007199254740995)",
    );
    // Exact values keep the generator's own messages and results.
    assert_refused(
        &munav(&["preset", "maze", "--set", "seed=9007199254740992"], None),
        "munav: preset: maze.seed: 9007199254740992 is out of range [0, 4294967295]",
    );
    let o = munav(&["preset", "maze", "--set", "seed=+4294967295"], None);
    assert!(o.status.success(), "{}", stderr(&o));
}

/// A `--set` value is judged by its digits, not by the f64 read from it:
/// `seed=1e-400` (read as 0) was taken as seed 0, and `distance=1e-400`
/// was refused as `0 is out of range`.
#[test]
fn preset_judges_a_value_by_its_digits() {
    for (name, set, message) in [
        (
            "maze",
            "seed=1e-400",
            "munav: preset: maze.seed: must be a whole number, got 1e-400",
        ),
        (
            "maze",
            "cols=5.00000000000000000001",
            "munav: preset: maze.cols: must be a whole number, got 5.00000000000000000001",
        ),
        (
            "empty",
            "distance=1e-400",
            "munav: preset: empty.distance: 1e-400 is out of range [1, 40]",
        ),
        (
            "empty",
            "distance=-1e-400",
            "munav: preset: empty.distance: -1e-400 is out of range [1, 40]",
        ),
        // Past f64's range (read as ±∞): it said `must be a finite number`.
        (
            "office",
            "n=1e309",
            "munav: preset: office.n: 1e309 is out of range [1, 8]",
        ),
        (
            "blocks",
            "angle=-1e309",
            "munav: preset: blocks.angle: -1e309 is out of range [",
        ),
    ] {
        assert_refused(&munav(&["preset", name, "--set", set], None), message);
    }
    // Whole however written; a real parameter rounds as every decimal does.
    for (name, set) in [
        ("maze", "seed=1.5e1"),
        ("maze", "seed=150e-1"),
        ("maze", "cols=.5e1"),
        ("maze", "seed=-0"),
        ("maze", "seed=0e-400"),
        ("blocks", "angle=1e-400"),
    ] {
        let o = munav(&["preset", name, "--set", set], None);
        assert!(o.status.success(), "{set}: {}", stderr(&o));
    }
    assert_eq!(
        stdout(&munav(&["preset", "maze", "--set", "seed=1.5e1"], None)),
        stdout(&munav(&["preset", "maze", "--set", "seed=15"], None))
    );
}

/// A refusal quotes the file's number as the file writes it, not as the
/// f64 read from it (`"version": 18446744073709551617` was quoted as
/// `1.8446744073709552e19`, `"dt": 1e-400` as `got 0`).
#[test]
fn a_scenario_refusal_quotes_its_number_as_written() {
    let with =
        |field: &str| format!(r#"{{"version": 1, "start": [0, 0], "goal": [5, 0], {field}}}"#);
    for (text, message) in [
        (
            r#"{"version": 18446744073709551617}"#.to_owned(),
            "standard input: malformed scenario: version: unsupported scenario version 18446744073709551617 (expected 1)",
        ),
        (
            with(r#""seed": 9007199254740993"#),
            "(got 9007199254740993)",
        ),
        (
            with(r#""dt": 1e-400"#),
            "standard input: dt: must be > 0 (got 1e-400)",
        ),
        (
            with(r#""obstacles": [{"type": "circle", "center": [2, 0], "radius": -0.0}]"#),
            "standard input: obstacles[0].radius: must be > 0 (got -0.0)",
        ),
        (
            with(r#""max_steps": 2e7"#),
            "standard input: max_steps: must be a whole number in [1, 10000000] (got 2e7)",
        ),
    ] {
        assert_refused(&munav(&["validate", "-"], Some(&text)), message);
    }
    // A budget from the command line is the option's, not the file's.
    assert_refused(
        &munav(
            &["run", "-", "--algo", "apf", "--max-steps", "1e20"],
            Some(&with(r#""max_steps": 5e0"#)),
        ),
        r#"'--max-steps <N>': must be a whole number in [1, 10000000] (got "1e20")"#,
    );
}

/// `validate` counts obstacles in words: `ok: 1 obstacle`.
#[test]
fn validate_counts_obstacles() {
    let one = r#"{"version": 1, "start": [0, 0], "goal": [5, 0],
        "obstacles": [{"type": "circle", "center": [2, 2], "radius": 0.5}]}"#;
    let o = munav(&["validate", "-"], Some(one));
    assert_eq!(stdout(&o).trim_end(), "ok: 1 obstacle");
    let o = munav(
        &["validate", "-"],
        Some(r#"{"version": 1, "start": [0, 0], "goal": [5, 0]}"#),
    );
    assert_eq!(stdout(&o).trim_end(), "ok: 0 obstacles");
}

#[test]
fn run_json_has_every_field() {
    let scenario = stdout(&munav(&["preset", "empty", "--set", "distance=4"], None));
    let o = munav(
        &["run", "-", "--algo", "bug2-left", "--json"],
        Some(&scenario),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert_eq!(text.trim_end().lines().count(), 1, "{text}");
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    let obj = v.as_object().unwrap();
    let mut keys: Vec<&str> = obj.keys().map(String::as_str).collect();
    keys.sort_unstable();
    assert_eq!(
        keys,
        [
            "contacts",
            "min_clearance",
            "obstacle_contacts",
            "path_length",
            "reached",
            "shortest_length",
            "status",
            "steps",
            "time"
        ]
    );
    assert_eq!(v["status"], "reached");
    assert_eq!(v["reached"], true);
    let path = v["path_length"].as_f64().unwrap();
    assert!((3.8..4.5).contains(&path), "path {path}");
    // An empty arena: the shortest path is the straight line.
    assert_eq!(v["shortest_length"].as_f64(), Some(4.0));
}

#[test]
fn run_reads_a_file_and_reports_timeout_exit_zero() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("blocks.json");
    let scenario = stdout(&munav(&["preset", "blocks"], None));
    std::fs::write(&path, scenario).unwrap();
    let file = path.to_string_lossy().into_owned();
    let o = munav(
        &["run", &file, "--algo", "apf", "--max-steps", "10", "--json"],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["status"], "timeout");
    assert_eq!(v["steps"], 10);
    // Around the blocks: longer than the straight line.
    let sc = munav::scenario::presets::default_scenario("blocks").unwrap();
    let straight = (sc.goal_point() - sc.start_point()).norm();
    assert!(v["shortest_length"].as_f64().unwrap() > straight);
}

/// A trace that may pass 1 GB is announced on standard error, once, after
/// its first 16,384 steps (a 10⁷-step trace wrote 1.2 GB without a
/// word); a smaller budget or a run that ends sooner says nothing. Here the
/// goal is 500 m away (20,000 steps, a 2 MB trace) under a budget of 10⁷.
#[test]
fn a_trace_that_may_pass_a_gigabyte_says_so() {
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("far.json");
    std::fs::write(
        &path,
        r#"{"version": 1, "start": [0, 0], "goal": [500, 0], "max_steps": 10000000}"#,
    )
    .unwrap();
    let file = path.to_string_lossy().into_owned();
    let trace = tmp.path().join("t.csv");
    let trace = trace.to_string_lossy().into_owned();
    let o = munav(
        &["run", &file, "--algo", "munav", "--trace", &trace, "--json"],
        None,
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let v: serde_json::Value = serde_json::from_str(&stdout(&o)).unwrap();
    assert_eq!(v["status"], "reached");
    let told = stderr(&o);
    assert!(
        told.starts_with("munav: --trace: about ")
            && told.contains(" GB if the run takes its budget of 10000000 steps (")
            && told.ends_with(" bytes a row so far); --max-steps bounds it\n")
            && told.lines().count() == 1,
        "{told:?}"
    );
    // A tenth of the budget: about 0.1 GB, nothing said; nor for a run that
    // ends before the first 16,384 steps.
    let o = munav(
        &[
            "run",
            &file,
            "--algo",
            "munav",
            "--trace",
            &trace,
            "--max-steps",
            "1000000",
        ],
        None,
    );
    assert!(o.status.success() && o.stderr.is_empty(), "{}", stderr(&o));
    std::fs::write(
        &path,
        r#"{"version": 1, "start": [0, 0], "goal": [100, 0], "max_steps": 10000000}"#,
    )
    .unwrap();
    let o = munav(&["run", &file, "--algo", "munav", "--trace", &trace], None);
    assert!(o.status.success() && o.stderr.is_empty(), "{}", stderr(&o));
}

#[test]
fn run_human_readable() {
    let scenario = stdout(&munav(&["preset", "empty", "--set", "distance=2"], None));
    let o = munav(&["run", "-", "--algo=bug2-right"], Some(&scenario));
    assert!(o.status.success(), "{}", stderr(&o));
    let text = stdout(&o);
    assert!(text.starts_with("bug2-right: reached after "), "{text}");
    assert!(text.contains(" contacts, min clearance "), "{text}");
    // No obstacle and no arena: the clearance is infinite (null in
    // --json), and it said `min clearance inf m`.
    let bare = r#"{"version": 1, "start": [0, 0], "goal": [2, 0]}"#;
    let text = stdout(&munav(&["run", "-", "--algo=munav"], Some(bare)));
    assert!(
        text.contains(" 0 contacts, no obstacle, shortest path 2.000 m"),
        "{text}"
    );
}

#[test]
fn run_refuses_bad_input() {
    let good = stdout(&munav(&["preset", "empty"], None));
    assert_refused(
        &munav(&["run", "/nonexistent/munav.json", "--algo", "apf"], None),
        "\"/nonexistent/munav.json\": No such file or directory",
    );
    // The system's words, without Rust's `(os error N)`: reading a
    // directory, writing a full device.
    let dir = std::env::temp_dir();
    let o = munav(&["run", dir.to_str().unwrap(), "--algo", "apf"], None);
    assert_refused(&o, "Is a directory");
    assert!(!stderr(&o).contains("os error"), "{}", stderr(&o));
    if let Some(o) = onto_full_stdout(&["preset", "empty"]) {
        assert_eq!(o.status.code(), Some(2));
        assert_eq!(
            String::from_utf8_lossy(&o.stderr).trim_end(),
            "munav: standard output: No space left on device"
        );
    }
    assert_refused(
        &munav(&["run", "-", "--algo", "apf"], Some("{ not json")),
        "malformed",
    );
    let inside = good.replacen("\"version\": 1", "\"version\": 7", 1);
    assert_refused(
        &munav(&["run", "-", "--algo", "apf"], Some(&inside)),
        "version",
    );
    let invalid = r#"{"version": 1, "start": [0, 0], "goal": [5, 0],
        "obstacles": [{"type": "circle", "center": [0, 0], "radius": 1}]}"#;
    assert_refused(
        &munav(&["run", "-", "--algo", "apf"], Some(invalid)),
        "start",
    );
    assert_refused(
        &munav(&["run", "-", "--algo", "dijkstra"], Some(&good)),
        "dijkstra",
    );
    assert_refused(&munav(&["run", "-"], Some(&good)), "--algo");
    assert_refused(
        &munav(&["run", "-", "--algo", "apf", "--fast"], Some(&good)),
        "--fast",
    );
    assert_refused(
        &munav(
            &["run", "-", "--algo", "apf", "--max-steps", "-3"],
            Some(&good),
        ),
        "--max-steps",
    );
    // A budget outside the format's range is refused by the option, with
    // one range for every value (`1e20` named 2^53, `2e7` 10,000,000).
    for n in ["0", "20000000", "1e20", "-3", "1.5"] {
        assert_refused(
            &munav(
                &["run", "-", "--algo", "apf", "--max-steps", n],
                Some(&good),
            ),
            &format!("'--max-steps <N>': must be a whole number in [1, 10000000] (got \"{n}\")"),
        );
    }
    assert_refused(&munav(&["launch"], None), "launch");
    assert_refused(&munav(&[], None), "missing command");
}

/// An endless or oversized input (a mistaken path, `/dev/zero`, a pipe that
/// never ends) is refused after the size limit, not read into memory
/// until the machine runs out of it.
#[test]
fn oversized_inputs_are_refused_after_the_limit() {
    let big = " ".repeat(munav::scenario::limits::MAX_JSON_BYTES + 1);
    assert_refused(
        &munav(&["run", "-", "--algo", "apf"], Some(&big)),
        "standard input: larger than the limit of 33554432 bytes",
    );
    assert_refused(
        &munav(&["validate", "-"], Some(&big)),
        "standard input: larger than the limit of 33554432 bytes",
    );
    if std::path::Path::new("/dev/zero").exists() {
        assert_refused(
            &munav(&["run", "/dev/zero", "--algo", "apf"], None),
            "\"/dev/zero\": larger than the limit of 33554432 bytes",
        );
        // Read once, by its content: not a map, so a scenario's limit (it
        // read on to a map's, 256 MiB).
        assert_refused(
            &munav(&["validate", "/dev/zero"], None),
            "\"/dev/zero\": larger than the limit of 33554432 bytes",
        );
        for kind in ["movingai", "image", "ros"] {
            assert_refused(
                &munav(&["import", "--kind", kind, "/dev/zero"], None),
                "larger than the limit of 268435456 bytes",
            );
        }
    }
    // A text that is not UTF-8 says so, with the file's name.
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().to_path_buf();
    let path = dir.join("latin1.json");
    std::fs::write(&path, b"{\"version\": 1, \"name\": \"\xe9\"}").unwrap();
    assert_refused(
        &munav(&["run", path.to_str().unwrap(), "--algo", "apf"], None),
        "not UTF-8 text",
    );
}

/// A long `munav run` (up to 10⁷ steps, hours on a heavy world) shows its
/// progress on a terminal (here the pseudo-terminal of util-linux
/// `script`): before, it printed nothing until the end. Without a terminal
/// (every other test) nothing but the outcome is printed.
#[test]
fn a_long_run_shows_its_progress_on_a_terminal() {
    let script = Command::new("script").arg("--version").output();
    if !script.is_ok_and(|o| o.status.success()) {
        eprintln!("skipped: no util-linux `script` to give munav a terminal");
        return;
    }
    let tmp = tempfile::tempdir().unwrap();
    let path = tmp.path().join("far.json");
    let far = r#"{"version": 1, "start": [0, 0], "goal": [999999, 0], "max_steps": 200000}"#;
    std::fs::write(&path, far).unwrap();
    let command = format!(
        "{} run {} --algo munav",
        env!("CARGO_BIN_EXE_munav"),
        path.display()
    );
    let o = Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    let plain = munav(&["run", &path.to_string_lossy(), "--algo", "munav"], None);
    let shown = String::from_utf8_lossy(&o.stdout);
    assert!(o.status.success(), "{shown}");
    assert!(shown.contains("/200000 steps"), "{shown:?}");
    assert!(
        shown.contains("munav: timeout after 200000 steps"),
        "{shown:?}"
    );
    assert!(plain.status.success());
    assert!(plain.stderr.is_empty(), "{}", stderr(&plain));
    assert!(stdout(&plain).starts_with("munav: timeout after 200000 steps"));
}

/// `munav validate -` of `text` on stdin with the address space limited to
/// `kib` KiB (`ulimit -v`): an allocation past it fails (the process aborts).
fn validate_within(kib: u32, text: &str) -> Output {
    let mut child = Command::new("sh")
        .arg("-c")
        .arg(format!(r#"ulimit -v {kib}; exec "$0" validate -"#))
        .arg(env!("CARGO_BIN_EXE_munav"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("sh starts");
    if let Some(mut pipe) = child.stdin.take() {
        let _ = pipe.write_all(text.as_bytes());
    }
    child.wait_with_output().expect("munav finishes")
}

/// A large text is refused by its counts before it is parsed, in a few
/// tens of MB: 300 000 events (20 MB of JSON) took 740 MB and 2.5 s to be
/// refused, 3 million small objects under an unknown key (30 MB) 2.6 GB;
/// under a limit of 250 MB both aborted with "memory allocation of 632
/// bytes failed".
#[test]
fn large_texts_are_refused_in_bounded_memory() {
    const KIB: u32 = 250_000;
    let ok = validate_within(KIB, r#"{"version": 1, "start": [0, 0], "goal": [5, 0]}"#);
    assert!(ok.status.success(), "stderr: {}", stderr(&ok));
    let event = r#"{"when":{"time":1},"do":{"type":"push","by":[0.1,0]}}"#;
    let events = format!(
        r#"{{"version":1,"start":[0,0],"goal":[5,0],"events":[{}]}}"#,
        vec![event; 300_000].join(",")
    );
    assert_refused(
        &validate_within(KIB, &events),
        "events: too many events (300000; at most 1000)",
    );
    let objects = format!(
        r#"{{"version":1,"start":[0,0],"goal":[5,0],"x":[{}]}}"#,
        vec![r#"{"a":0}"#; 3_000_000].join(",")
    );
    assert_refused(
        &validate_within(KIB, &objects),
        "more than 1000000 values in all",
    );
}

/// A scenario saved as UTF-16 (Windows Notepad's "Unicode") says so, and an
/// empty one says it is empty: they were refused as `not UTF-8 text
/// (invalid utf-8 sequence of 1 bytes from index 0)` and `EOF while parsing
/// a value at line 1 column 0`.
#[test]
fn utf16_and_empty_texts_say_what_they_are() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().to_path_buf();
    let text = r#"{"version": 1, "start": [0, 0], "goal": [5, 0]}"#;
    for (name, bom, big_endian) in [
        ("le.json", [0xFF, 0xFE], false),
        ("be.json", [0xFE, 0xFF], true),
    ] {
        let mut bytes = bom.to_vec();
        for unit in text.encode_utf16() {
            let pair = if big_endian {
                unit.to_be_bytes()
            } else {
                unit.to_le_bytes()
            };
            bytes.extend(pair);
        }
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap();
        assert_refused(
            &munav(&["validate", path.to_str().unwrap()], None),
            &format!(
                "not UTF-8 text: it is UTF-16 (it starts with the byte-order mark {:02X} {:02X}); save it as UTF-8",
                bom[0], bom[1]
            ),
        );
    }
    for empty in ["", "\u{feff}", " \r\n\t"] {
        assert_refused(
            &munav(&["validate", "-"], Some(empty)),
            "standard input: malformed scenario: the scenario text is empty",
        );
    }
    let map = dir.join("le.map");
    let mut bytes = vec![0xFF, 0xFE];
    for unit in "type octile\nheight 1\nwidth 1\nmap\n.\n".encode_utf16() {
        bytes.extend(unit.to_le_bytes());
    }
    std::fs::write(&map, bytes).unwrap();
    assert_refused(
        &munav(&["validate", map.to_str().unwrap()], None),
        "not UTF-8 text: it is UTF-16",
    );
}

/// A refusal whose stderr cannot be written (`2>/dev/full`) still exits
/// with status 2, and a run's notes on such a stderr do not stop it:
/// `eprintln!` panicked there (status 101).
#[test]
fn a_stderr_that_cannot_be_written_keeps_the_exit_status() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return; // no /dev/full on this system
    };
    let status = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_munav"))
            .args(args)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(full.try_clone().unwrap())
            .status()
            .unwrap()
            .code()
    };
    assert_eq!(
        status(&["run", "/no/such/file.json", "--algo", "munav"]),
        Some(2)
    );
    assert_eq!(status(&["presets", "no-such-family"]), Some(2));
    let out = tempfile::tempdir().unwrap();
    let dir = out.path().to_str().unwrap();
    assert_eq!(
        status(&[
            "experiments",
            "--quick",
            "--family",
            "blocks-n",
            "--out",
            dir
        ]),
        Some(0)
    );
}

/// `munav experiments`' summary on a standard output that cannot be
/// written (`> /dev/full`) is refused with status 2 and says so, and one
/// whose reader has gone (`| head -1`) ends quietly with status 0, as the
/// other commands' output does: its `println!` panicked (status 101).
#[test]
fn experiments_output_onto_a_full_or_closed_stdout() {
    let out = tempfile::tempdir().unwrap();
    let dir = out.path().to_str().unwrap();
    let args = [
        "experiments",
        "--quick",
        "--family",
        "blocks-n",
        "--out",
        dir,
    ];
    if let Some(o) = onto_full_stdout(&args) {
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains("munav: standard output: "), "{err}");
    }
    // A reader that has gone before the summary is written.
    let o = onto_closed_stdout(&args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
}

/// `--help`, `--version` and `help` on a standard output that cannot be
/// written (`> /dev/full`) exit 2 and say so, as every command's output
/// does (they exited 0 with nothing written); a reader that has gone
/// (`| head -1`) still ends quietly with status 0.
#[test]
fn help_and_version_onto_a_full_or_closed_stdout() {
    for args in [
        &["--help"][..],
        &["--version"],
        &["help", "run"],
        &["run", "-h"],
    ] {
        if let Some(o) = onto_full_stdout(args) {
            let err = String::from_utf8_lossy(&o.stderr);
            assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
            assert!(
                err.starts_with("munav: standard output: "),
                "{args:?}: {err}"
            );
            assert_eq!(err.lines().count(), 1, "{args:?}: {err}");
        }
        let o = onto_closed_stdout(args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{args:?}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
}

/// A signal that ends `munav run --trace` part way (Ctrl-C's SIGINT,
/// `kill`'s SIGTERM) removes the temporary file the trace was being written
/// to and leaves the file already there as it was; the process still dies
/// of the signal. `.t.csv.munav-PID.tmp` was left behind, as large as the
/// trace so far (60 MB after 2 s; gigabytes for a long run). A signal
/// ignored on entry (`trap '' INT`, a background job of a script) stays
/// ignored. Linux only: elsewhere the ignored signals are not known, and
/// the handler is not set up.
#[cfg(target_os = "linux")]
#[test]
fn a_signal_during_a_trace_leaves_no_temporary_file() {
    use std::os::unix::process::ExitStatusExt;
    use std::time::{Duration, Instant};
    // 2 000 moving discs make a step slow, and cap the run at 50 000 steps
    // (seconds in release, a trace of about 14 MB if it were not stopped).
    let discs: Vec<String> = (0..2000)
        .map(|i| {
            format!(
                r#"{{"type": "circle", "center": [{}, {}], "radius": 0.1,
                    "motion": {{"type": "linear", "velocity": [0.1, 0.05]}}}}"#,
                10.0 + f64::from(i % 50) * 0.5,
                10.0 + f64::from(i / 50) * 0.5
            )
        })
        .collect();
    let dir = tempfile::tempdir().unwrap();
    let scenario = dir.path().join("s.json");
    std::fs::write(
        &scenario,
        format!(
            r#"{{"version": 1, "start": [1, 1], "goal": [999, 999],
                "bounds": {{"min": [0, 0], "max": [1000, 1000]}},
                "obstacles": [{}], "max_steps": 50000}}"#,
            discs.join(",")
        ),
    )
    .unwrap();
    let trace = dir.path().join("t.csv");
    let temporary = |dir: &std::path::Path| {
        std::fs::read_dir(dir)
            .unwrap()
            .filter_map(Result::ok)
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|n| n.ends_with(".tmp"))
            .collect::<Vec<_>>()
    };
    // Started through `sh` with `ignore` ignored (`exec` keeps it so).
    let start = |ignore: &str| {
        std::fs::write(&trace, "kept\n").unwrap();
        let mut child = Command::new("sh")
            .arg("-c")
            .arg(format!(
                "trap '' {ignore}; exec \"$0\" run --algo munav --trace \"$1\" \"$2\""
            ))
            .arg(env!("CARGO_BIN_EXE_munav"))
            .arg(&trace)
            .arg(&scenario)
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        // The signal once the temporary file is there (the handler is set
        // up before the command runs).
        let since = Instant::now();
        while temporary(dir.path()).is_empty() {
            if since.elapsed() > Duration::from_secs(120) || child.try_wait().unwrap().is_some() {
                let _ = child.kill();
                panic!("no temporary trace file appeared beside t.csv");
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        child
    };
    let kill = |signal: &str, child: &std::process::Child| {
        let sent = Command::new("kill")
            .arg(format!("-{signal}"))
            .arg(child.id().to_string())
            .status()
            .unwrap();
        assert!(sent.success(), "kill -{signal}");
    };
    for (signal, number) in [("INT", 2), ("TERM", 15)] {
        let child = start("USR2");
        kill(signal, &child);
        let o = child.wait_with_output().unwrap();
        assert_eq!(
            o.status.signal(),
            Some(number),
            "SIG{signal}: {:?} {}",
            o.status,
            String::from_utf8_lossy(&o.stderr)
        );
        assert_eq!(temporary(dir.path()), Vec::<String>::new(), "SIG{signal}");
        assert_eq!(
            std::fs::read_to_string(&trace).unwrap(),
            "kept\n",
            "SIG{signal}"
        );
    }
    // Ignored on entry: the run goes on past the SIGINT, then SIGTERM ends it.
    let mut child = start("INT");
    kill("INT", &child);
    std::thread::sleep(Duration::from_millis(300));
    let running = child.try_wait().unwrap().is_none();
    kill("TERM", &child);
    let o = child.wait_with_output().unwrap();
    assert!(running, "an ignored SIGINT ended the run: {:?}", o.status);
    assert_eq!(o.status.signal(), Some(15), "{:?}", o.status);
}
