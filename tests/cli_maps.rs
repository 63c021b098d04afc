//! The map commands of the `munav` tool, run as a separate process on the
//! shipped example maps: `import`, `validate`, `run --trace`, `scen`, and
//! bad map files refused on one line with exit status 2.

#![expect(
    clippy::unwrap_used,
    clippy::expect_used,
    clippy::panic,
    reason = "a test fails by panicking"
)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use tempfile::TempDir;

use munav::Scenario;
use munav::scenario::Obstacle;

#[path = "../src/xorshift.rs"]
mod xorshift;

const MAPS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/maps");

fn munav(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(args)
        .output()
        .expect("the munav binary starts")
}

fn map(name: &str) -> String {
    format!("{MAPS}/{name}")
}

/// A fresh scratch directory `munav-cli-maps-NAME-*` in the system's
/// temporary folder, removed with everything in it when the test drops it
/// (also when the test fails). It reads as its path.
fn scratch(name: &str) -> Scratch {
    Scratch(
        tempfile::Builder::new()
            .prefix(&format!("munav-cli-maps-{name}-"))
            .tempdir()
            .unwrap(),
    )
}

/// A [`scratch`] directory: a [`TempDir`] that reads as its [`Path`].
struct Scratch(TempDir);

impl std::ops::Deref for Scratch {
    type Target = Path;
    fn deref(&self) -> &Path {
        self.0.path()
    }
}

impl AsRef<Path> for Scratch {
    fn as_ref(&self) -> &Path {
        self.0.path()
    }
}

/// Writes `text` as the file `name` in `dir`; its path.
fn written(dir: &Path, name: &str, text: impl AsRef<[u8]>) -> String {
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_owned()
}

/// The text of the short run the `--trace` tests write traces of: 5 m in
/// an empty world (about 200 steps; 10 with `--max-steps 10`).
const SHORT_RUN: &str = r#"{"version": 1, "start": [0, 0], "goal": [5, 0]}"#;

/// A scratch directory `name` holding [`SHORT_RUN`] as `s.json`: the
/// directory and the scenario's path.
fn short_run(name: &str) -> (Scratch, PathBuf) {
    let dir = scratch(name);
    let scenario = dir.join("s.json");
    std::fs::write(&scenario, SHORT_RUN).unwrap();
    (dir, scenario)
}

/// `munav ARGS` with the file-size limit at `blocks` (`ulimit -f`): a write
/// past it fails (EFBIG) instead of stopping the process.
fn munav_with_file_limit(blocks: u32, args: &[&str]) -> Output {
    Command::new("sh")
        .arg("-c")
        .arg(format!(
            r#"trap '' XFSZ; ulimit -f {blocks}; exec "$0" "$@""#
        ))
        .arg(env!("CARGO_BIN_EXE_munav"))
        .args(args)
        .output()
        .unwrap()
}

/// The names of the entries of `dir`.
fn names_in(dir: &Path) -> Vec<std::ffi::OsString> {
    std::fs::read_dir(dir)
        .unwrap()
        .filter_map(Result::ok)
        .map(|e| e.file_name())
        .collect()
}

fn assert_refused(o: &Output, needle: &str) {
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "stderr: {err}");
    assert!(o.stdout.is_empty());
    assert_eq!(err.trim_end().lines().count(), 1, "stderr: {err}");
    assert!(err.contains(needle), "{needle:?} not in {err:?}");
}

#[test]
fn import_prints_a_valid_scenario_from_every_format() {
    let mut cells = Vec::new();
    for file in ["office.map", "office.yaml", "office.png", "office.pgm"] {
        let o = munav(&["import", &map(file)]);
        assert!(
            o.status.success(),
            "{file}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let s = Scenario::from_json(&String::from_utf8_lossy(&o.stdout)).unwrap();
        let [
            Obstacle::Grid {
                width,
                height,
                cells: c,
                resolution,
                ..
            },
        ] = s.obstacles.as_slice()
        else {
            panic!("{file}: one grid obstacle expected");
        };
        assert_eq!((*width, *height), (64, 40));
        assert_eq!(*resolution, if file.ends_with(".yaml") { 0.5 } else { 1.0 });
        cells.push(c.clone());
    }
    assert!(cells.windows(2).all(|w| w[0] == w[1]));
    // A .scen problem: cell (x, y) from the top-left, at the cell's centre.
    let o = munav(&[
        "import",
        &map("rooms.map"),
        "--scen",
        &map("rooms.scen"),
        "--index",
        "0",
        "--cell",
        "0.5",
    ]);
    assert!(o.status.success());
    let s = Scenario::from_json(&String::from_utf8_lossy(&o.stdout)).unwrap();
    let first = std::fs::read_to_string(map("rooms.scen")).unwrap();
    let f: Vec<f64> = first
        .lines()
        .nth(1)
        .unwrap()
        .split('\t')
        .skip(4)
        .take(2)
        .map(|v| v.parse().unwrap())
        .collect();
    assert_eq!(s.start, [(f[0] + 0.5) * 0.5, (32.0 - f[1] - 0.5) * 0.5]);
    // The budget: the map's own (at least 100 000 steps) for this short
    // problem, 50 × the optimal length at full speed (the success
    // benchmark's rule) for a long one: 400 cells of 0.5 m at 0.5 m/s and
    // dt = 0.05 s. A problem longer than the success benchmark's cap
    // (2 000 000 steps) keeps the whole rule, 5 000 cells of 0.5 m →
    // 5 000 000 steps, up to the format's 10 000 000 (50 000 cells would
    // be 50 000 000).
    assert_eq!(s.max_steps, 100_000);
    let dir = scratch("budget");
    // A map large enough to hold paths of 50 000 cells (a .scen's optimal
    // length is refused past 1.5 × its cells): open, 200 × 200.
    let open = written(
        &dir,
        "open.map",
        format!(
            "type octile\nheight 200\nwidth 200\nmap\n{}",
            format!("{}\n", ".".repeat(200)).repeat(200)
        ),
    );
    for (optimal, budget) in [
        ("400.0", 400_000),
        ("5000.0", 5_000_000),
        ("50000.0", 10_000_000),
    ] {
        let long = written(
            &dir,
            "long.scen",
            format!("version 1\n9\topen.map\t200\t200\t21\t9\t15\t9\t{optimal}\n"),
        );
        let o = munav(&[
            "import", &open, "--scen", &long, "--index", "0", "--cell", "0.5",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let s = Scenario::from_json(&String::from_utf8_lossy(&o.stdout)).unwrap();
        assert_eq!(s.max_steps, budget, "optimal {optimal}");
    }
    // Explicit cells.
    let o = munav(&[
        "import",
        &map("rooms.map"),
        "--start",
        "1,1",
        "--goal",
        "42,30",
    ]);
    let s = Scenario::from_json(&String::from_utf8_lossy(&o.stdout)).unwrap();
    assert_eq!((s.start, s.goal), ([1.5, 30.5], [42.5, 1.5]));
    assert_refused(
        &munav(&[
            "import",
            &map("rooms.map"),
            "--start",
            "0,0",
            "--goal",
            "42,30",
        ]),
        "start: cell (0, 0) is occupied (a wall of the map; row 0 at the top)",
    );
    assert_refused(
        &munav(&[
            "import",
            &map("rooms.map"),
            "--scen",
            &map("rooms.scen"),
            "--index",
            "99",
        ]),
        "--index: 99 is past the last problem",
    );
}

#[test]
fn validate_says_ok_or_names_the_problem() {
    for file in ["maze.map", "maze.yaml", "maze.png", "maze.scen"] {
        let o = munav(&["validate", &map(file)]);
        assert!(o.status.success(), "{file}");
        assert!(String::from_utf8_lossy(&o.stdout).starts_with("ok"));
    }
    let dir = scratch("validate");
    let bad = written(
        &dir,
        "bad.json",
        r#"{"version": 1, "start": [0.5, 0.5], "goal": [1.5, 0.5], "obstacles": [{"type": "grid", "origin": [0, 0], "resolution": 1, "width": 2, "height": 1, "cells": "AQ"}]}"#,
    );
    assert_refused(&munav(&["validate", &bad]), "obstacles[0].cells");
}

#[test]
fn bad_map_files_are_refused_on_one_line() {
    let dir = scratch("bad");
    // Isolated obstacle cells on every other column and row: 5 primitives
    // each, 1 310 720 in all (docs/LIMITS.md).
    let dots: Vec<u8> = {
        let mut text = b"type octile\nheight 1024\nwidth 1024\nmap\n".to_vec();
        for r in 0..1024 {
            for c in 0..1024 {
                text.push(if r % 2 == 0 && c % 2 == 0 { b'@' } else { b'.' });
            }
            text.push(b'\n');
        }
        text
    };
    let cases: [(&str, &[u8], &str); 12] = [
        (
            "dots.map",
            &dots,
            "map: its boundary and interior make 1310720 primitives, more than the limit",
        ),
        ("truncated.map", b"type octile\nheight 4\n", "truncated header"),
        ("wide.map", b"type octile\nheight 1\nwidth 3\nmap\n....\n", "line 5: 4 cells, expected 3 (width)"),
        ("odd.map", b"type octile\nheight 1\nwidth 3\nmap\n.x.\n", "unknown map character 'x'"),
        ("empty.map", b"type octile\nheight 0\nwidth 0\nmap\n", "width: must be"),
        ("huge.map", b"type octile\nheight 100000\nwidth 100000\nmap\n", "too large"),
        ("lost.yaml", b"image: nowhere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "image: "),
        ("junk.png", b"\x89PNG\r\n\x1a\nnot really", "PNG"),
        // An emptied file (`munav import m.map > m.map`) was `truncated
        // header`, `not a PGM (P5 or P2) or PNG picture`.
        // Was Rust's `1..=65535`.
        ("maxval.pgm", b"P5 2 1 65536\n\0\0\0\0", "PGM maximum value must be in [1, 65535] (got 65536)"),
        ("zero.map", b"", "zero.map\": the file is empty"),
        ("zero.png", b"", "zero.png\": the file is empty"),
        ("zero.yaml", b"image: zero.png\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n", "zero.png\": the file is empty"),
    ];
    for (name, bytes, needle) in cases {
        let path = written(&dir, name, bytes);
        assert_refused(&munav(&["import", &path]), needle);
        assert_refused(&munav(&["validate", &path]), needle);
    }
}

#[test]
fn run_trace_writes_every_step_and_channel() {
    let dir = scratch("trace");
    let scenario = dir.join("rooms.json");
    let o = munav(&[
        "import",
        &map("rooms.map"),
        "--scen",
        &map("rooms.scen"),
        "--index",
        "4",
    ]);
    std::fs::write(&scenario, &o.stdout).unwrap();
    let trace = dir.join("trace.csv");
    let o = munav(&[
        "run",
        scenario.to_str().unwrap(),
        "--algo",
        "munav",
        "--json",
        "--trace",
        trace.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let outcome: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(outcome["status"], "reached");
    let csv = std::fs::read_to_string(&trace).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(&header[..5], ["step", "time", "x", "y", "heading"]);
    for channel in ["alpha_hat", "alpha", "alpha_ub", "beta", "UL"] {
        assert!(header.contains(&channel), "{channel} in {header:?}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let steps = outcome["steps"].as_u64().unwrap() as usize;
    assert_eq!(rows.len(), steps + 1);
    assert!(rows.iter().all(|r| r.len() == header.len()));
    let last = rows.last().unwrap();
    let goal = Scenario::from_json(&std::fs::read_to_string(&scenario).unwrap())
        .unwrap()
        .goal;
    let (x, y): (f64, f64) = (last[2].parse().unwrap(), last[3].parse().unwrap());
    assert!(munav::math::hypot(x - goal[0], y - goal[1]) <= 0.1 + 1e-9);
    assert_refused(
        &munav(&[
            "run",
            scenario.to_str().unwrap(),
            "--algo",
            "munav",
            "--trace",
            "/nonexistent/dir/t.csv",
        ]),
        "--trace",
    );
}

/// `scen`'s header writes the cell size in its shortest digits (`0.7 m`,
/// not the 0.69999999999999995559 that `0.7` is stored as).
#[test]
fn scen_header_writes_the_cell_in_shortest_digits() {
    let o = munav(&[
        "scen",
        &map("rooms.map"),
        &map("rooms.scen"),
        "--cell",
        "0.7",
        "--limit",
        "1",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let out = String::from_utf8_lossy(&o.stdout);
    let header = out.lines().next().unwrap_or_default();
    assert!(header.ends_with("(44 × 32 cells, 0.7 m each)"), "{header}");
}

#[test]
fn scen_reports_buckets_for_each_algorithm() {
    let o = munav(&[
        "scen",
        &map("rooms.map"),
        &map("rooms.scen"),
        "--algo",
        "munav",
        "--algo",
        "bug2-left",
        "--every",
        "3",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&o.stdout).unwrap();
    for algo in ["munav", "bug2-left"] {
        let all = rows
            .iter()
            .find(|r| r["algorithm"] == algo && r["bucket"].is_null())
            .unwrap();
        assert_eq!(all["problems"], 8);
        let per_bucket: u64 = rows
            .iter()
            .filter(|r| r["algorithm"] == algo && !r["bucket"].is_null())
            .map(|r| r["problems"].as_u64().unwrap())
            .sum();
        assert_eq!(per_bucket, 8);
        let rate = all["success_rate"].as_f64().unwrap();
        assert!(rate >= 0.5, "{algo}: {rate}");
        // Any-angle paths may beat the octile optimum by up to 8 %.
        assert!(all["ratio_median"].as_f64().unwrap() > 0.9);
    }
    // Text report, bucket filter.
    let o = munav(&[
        "scen",
        &map("rooms.map"),
        &map("rooms.scen"),
        "--buckets",
        "0-3",
    ]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("path/optimal"), "{text}");
    assert!(
        text.lines()
            .any(|l| l.starts_with("munav") && l.contains(" all "))
    );
    assert_refused(
        &munav(&[
            "scen",
            &map("rooms.map"),
            &map("rooms.scen"),
            "--buckets",
            "900",
        ]),
        "no problem selected",
    );
    // An algorithm given twice ran every problem twice, each row printed
    // twice.
    assert_refused(
        &munav(&[
            "scen",
            &map("rooms.map"),
            &map("rooms.scen"),
            "--algo",
            "munav",
            "--algo",
            "bug2-left",
            "--algo=munav",
        ]),
        "munav: --algo: munav is given twice",
    );
    // A whole number past a bucket's range was said not to be one.
    assert_refused(
        &munav(&[
            "scen",
            &map("rooms.map"),
            &map("rooms.scen"),
            "--buckets",
            "2-4294967296",
        ]),
        "\"4294967296\" is past the largest bucket number, 4294967295",
    );
    // A list starting with `-` reaches its parser (it was clap's
    // `unexpected argument '-1' found (tip: … use '-- -1')`), and a range
    // missing a side is named (it said `"" is not a bucket number`).
    for (list, needle) in [
        (
            "-1",
            "\"-1\" is not a bucket number or range (a whole number ≥ 0, or A-B)",
        ),
        ("-3-5", "\"-3-5\" is not a bucket number or range"),
        ("0,3-", "\"3-\" is not a bucket number or range"),
    ] {
        assert_refused(
            &munav(&[
                "scen",
                &map("rooms.map"),
                &map("rooms.scen"),
                "--buckets",
                list,
            ]),
            needle,
        );
    }
    // A cell of 1e-300 m (the header wrote it as 301 decimals) is now
    // refused before any run: scen_refuses_a_map_the_robot_fits_nowhere….
    assert_refused(
        &munav(&["scen", &map("rooms.map"), &map("office.scen")]),
        "differs from the map's",
    );
    // A problem that starts in a wall: counted as invalid in the table, and
    // the reason given once on stderr.
    let dir = scratch("scen");
    let scen = written(
        &dir,
        "wall.scen",
        "version 1\n1\trooms.map\t44\t32\t21\t9\t15\t9\t6\n1\trooms.map\t44\t32\t0\t0\t15\t9\t20\n",
    );
    let o = munav(&["scen", &map("rooms.map"), &scen]);
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stdout).contains("(1 invalid)"));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(
        err.contains("1 of 2 runs could not be run; the first, problem 1 (munav): start:"),
        "{err}"
    );
}

/// Found by probing the importers (before → now):
/// `scen --max-steps 0` counted every problem as invalid with exit 0 → refused;
/// a byte-order mark before `type octile` was an unknown header line → read past;
/// `--cell 1e5` made a step budget over the format's limit and was refused
/// for `max_steps`, which the user never gave → the budget is capped;
/// `--cell 1e300` was refused naming `start` → names `cell`;
/// a ROS `origin` of 1e300 was refused naming `start` → names `origin`.
#[test]
fn importer_options_and_headers_found_by_probing() {
    let dir = scratch("probes");
    let open = &written(
        &dir,
        "open.map",
        "type octile\nheight 5\nwidth 5\nmap\n.....\n.....\n.....\n.....\n.....\n",
    );
    let scen = &written(
        &dir,
        "open.scen",
        "version 1\n0\topen.map\t5\t5\t0\t0\t4\t4\t5.6\n",
    );
    for n in ["0", "10000001", "1e20"] {
        assert_refused(
            &munav(&["scen", open, scen, "--max-steps", n]),
            &format!("'--max-steps <N>': must be a whole number in [1, 10000000] (got \"{n}\")"),
        );
    }
    let bom = written(
        &dir,
        "bom.map",
        "\u{feff}type octile\r\nheight 1\r\nwidth 3\r\nmap\r\n...\r\n",
    );
    let o = munav(&["validate", &bom]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let bom_scen = written(
        &dir,
        "bom.scen",
        "\u{feff}version 1\n0\topen.map\t5\t5\t0\t0\t4\t4\t5.6\n",
    );
    let o = munav(&["import", open, "--scen", &bom_scen, "--index", "0"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));

    let o = munav(&["import", open, "--cell", "1e5"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let s = Scenario::from_json(&String::from_utf8_lossy(&o.stdout)).unwrap();
    assert_eq!(s.max_steps, munav::scenario::limits::MAX_STEPS);
    assert_refused(
        &munav(&["import", open, "--cell", "1e300"]),
        "cell: a 5 × 5 map of 1e300 m cells reaches (5e300, 5e300), beyond ±1e6 m",
    );
    written(&dir, "far.pgm", b"P2 2 2 255 255 255 255 255\n");
    let yaml = written(
        &dir,
        "far.yaml",
        "image: far.pgm\nresolution: 0.05\norigin: [1e300, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    );
    assert_refused(
        &munav(&["validate", &yaml]),
        "origin: must be within ±1e6 m (got [1e300, 0])",
    );
    std::fs::write(
        &yaml,
        "image: far.pgm\nresolution: 1e7\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    )
    .unwrap();
    assert_refused(
        &munav(&["validate", &yaml]),
        "resolution: a 2 × 2 map of 10000000 m cells",
    );

    // Cells too small for the robot name the option that fixes it and the
    // size that would; a map with no free cell says so.
    assert_refused(
        &munav(&["import", open, "--cell", "1e-9"]),
        "cell: at 1e-9 m per cell the widest free space (5 × 5 cells, 5e-9 m) is not wider than the robot (0.2 m across): a cell size above 0.04 m would fit it",
    );
    let o = munav(&["import", open, "--cell", "0.041"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let full = written(
        &dir,
        "full.map",
        "type octile\nheight 2\nwidth 2\nmap\n@@\n@@\n",
    );
    assert_refused(&munav(&["import", &full]), "map: every cell is occupied");
    // A header key given twice (the last won) and a P2 picture with more
    // values than its size are refused, not read with the wrong size.
    let twice = written(
        &dir,
        "twice.map",
        "type octile\nheight 1\nwidth 3\nwidth 1\nmap\n.\n",
    );
    assert_refused(
        &munav(&["validate", &twice]),
        "line 4: width: given twice in the header",
    );
    let long = written(&dir, "long.pgm", b"P2 2 1 255\n255 255\n255 255\n");
    assert_refused(
        &munav(&["validate", &long]),
        "image: P2 raster: more than the 2 × 1 pixel values of the header",
    );
}

/// `--trace` never loses a file: one naming the scenario itself is refused
/// before the run (the CSV replaced the scenario), and a trace that fails
/// part way (here a file-size limit of 1 KiB, EFBIG) leaves a file already
/// there as it was (it was truncated) and no partial trace; a trace that
/// succeeds replaces it, and one to a device (`/dev/null`) is written there.
#[test]
fn failed_experiments_lose_no_file() {
    // RESULTS.md and the figures already there are kept when writing them
    // fails (here: a file-size limit below a figure's size).
    let dir = scratch("experiments-keep");
    let figures = dir.join("figures");
    std::fs::create_dir_all(&figures).unwrap();
    let kept = [
        "RESULTS.md",
        "figures/blocks-n.svg",
        "figures/blocks-d.svg",
        "figures/blocks-angle.svg",
    ];
    for name in kept {
        std::fs::write(dir.join(name), "precious\n").unwrap();
    }
    let out = dir.to_str().unwrap();
    let limited = munav_with_file_limit(
        16,
        &["experiments", "--quick", "--family", "blocks", "--out", out],
    );
    let err = String::from_utf8_lossy(&limited.stderr);
    assert_eq!(limited.status.code(), Some(2), "stderr: {err}");
    let last = err.trim_end().lines().last().unwrap_or_default();
    assert!(last.contains("cannot write"), "{last:?}");
    for name in kept {
        assert_eq!(
            std::fs::read_to_string(dir.join(name)).unwrap(),
            "precious\n",
            "{name}"
        );
    }
    let left = names_in(&figures);
    assert_eq!(left.len(), 3, "{left:?}");
    // Without the limit, every file is replaced.
    let o = munav(&["experiments", "--quick", "--family", "blocks", "--out", out]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    for name in kept {
        assert_ne!(
            std::fs::read_to_string(dir.join(name)).unwrap(),
            "precious\n",
            "{name}"
        );
    }
}

#[test]
fn a_failed_trace_loses_no_file() {
    let (dir, scenario) = short_run("trace-keep");
    let text = SHORT_RUN;
    let s = scenario.to_str().unwrap();
    let o = munav(&["run", s, "--algo", "munav", "--trace", s]);
    assert_refused(&o, "is the scenario file itself");
    assert_eq!(std::fs::read_to_string(&scenario).unwrap(), text);
    // The same file through another path.
    let other = format!("{}/./s.json", dir.display());
    let o = munav(&["run", s, "--algo", "munav", "--trace", &other]);
    assert_refused(&o, "is the scenario file itself");
    assert_eq!(std::fs::read_to_string(&scenario).unwrap(), text);
    // The same file through a hard link, which the trace writes in place:
    // the scenario became the trace.
    let linked = dir.join("linked.json");
    if std::fs::hard_link(&scenario, &linked).is_ok() {
        let o = munav(&[
            "run",
            s,
            "--algo",
            "munav",
            "--trace",
            linked.to_str().unwrap(),
        ]);
        assert_refused(&o, "is the scenario file itself");
        assert_eq!(std::fs::read_to_string(&scenario).unwrap(), text);
        std::fs::remove_file(&linked).unwrap();
    }
    // The scenario read from standard input redirected from the file: the
    // trace replaced it.
    let o = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(["run", "-", "--algo", "munav", "--trace", s])
        .stdin(std::fs::File::open(&scenario).unwrap())
        .output()
        .unwrap();
    assert_refused(&o, "is the file standard input was read from");
    assert_eq!(std::fs::read_to_string(&scenario).unwrap(), text);
    // `--trace -` wrote a file named `-` in the working directory.
    let o = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(["run", s, "--algo", "munav", "--trace", "-"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_refused(&o, r#"--trace "-": standard output carries the outcome"#);
    assert!(!dir.join("-").exists());

    let t = &written(&dir, "t.csv", "precious\n");
    let limited = munav_with_file_limit(1, &["run", s, "--algo", "munav", "--trace", t]);
    assert_refused(&limited, "--trace");
    assert_eq!(std::fs::read_to_string(t).unwrap(), "precious\n");
    let left = names_in(&dir);
    assert_eq!(left.len(), 2, "{left:?}");

    let o = munav(&["run", s, "--algo", "munav", "--trace", t]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(
        std::fs::read_to_string(t)
            .unwrap()
            .starts_with("step,time,x,y,heading")
    );
    let o = munav(&["run", s, "--algo", "munav", "--trace", "/dev/null"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

/// A start or goal on a wall is named as given, (column, row from the
/// top): the scenario's validation named the grid's cell with rows from
/// the bottom (`--start 0,0` on the 32-row rooms map said `occupied cell
/// (column 0, row 31)`), also for a `.scen` problem.
#[test]
fn a_start_on_a_wall_is_named_as_given() {
    assert_refused(
        &munav(&[
            "import",
            &map("rooms.map"),
            "--start",
            "0,0",
            "--goal",
            "20,9",
        ]),
        "munav: start: cell (0, 0) is occupied (a wall of the map; row 0 at the top)",
    );
    assert_refused(
        &munav(&[
            "import",
            &map("rooms.png"),
            "--start",
            "20,9",
            "--goal",
            "43,1",
        ]),
        "munav: goal: cell (43, 1) is occupied",
    );
    let dir = scratch("wall-start");
    let s = &written(
        &dir,
        "w.scen",
        "version 1\n1\trooms.map\t44\t32\t0\t2\t15\t9\t20\n",
    );
    assert_refused(
        &munav(&["import", &map("rooms.map"), "--scen", s, "--index", "0"]),
        "munav: start: cell (0, 2) is occupied",
    );
    let o = munav(&["scen", &map("rooms.map"), s]);
    assert!(o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.ends_with("problem 0 (munav): start: cell (0, 2) is occupied (a wall of the map; row 0 at the top)\n"), "{err}");
}

/// A trace onto a symbolic link writes the file the link names, as `>`
/// does, and the link stays: the temporary file was renamed over the link
/// when it dangled (the link became a regular file). A file already there
/// keeps its permissions; a read-only one is refused, not replaced; a loop
/// of links is refused.
#[cfg(unix)]
#[test]
fn a_trace_through_a_link_writes_the_file_it_names() {
    use std::os::unix::fs::{PermissionsExt, symlink};
    let (dir, scenario) = short_run("trace-link");
    let s = scenario.to_str().unwrap();
    let trace = |link: &Path| {
        munav(&[
            "run",
            s,
            "--algo",
            "munav",
            "--max-steps",
            "10",
            "--trace",
            link.to_str().unwrap(),
        ])
    };
    std::fs::create_dir_all(dir.join("out")).unwrap();
    for (name, target) in [
        ("live.csv", "out/live-target.csv"),
        ("dangling.csv", "out/new.csv"),
    ] {
        if name == "live.csv" {
            std::fs::write(dir.join(target), "old\n").unwrap();
            std::fs::set_permissions(dir.join(target), std::fs::Permissions::from_mode(0o600))
                .unwrap();
        }
        let link = dir.join(name);
        symlink(target, &link).unwrap();
        let o = trace(&link);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert!(
            std::fs::symlink_metadata(&link)
                .unwrap()
                .file_type()
                .is_symlink(),
            "{name}"
        );
        let written = std::fs::read_to_string(dir.join(target)).unwrap();
        assert_eq!(written.lines().count(), 12, "{name}");
        if name == "live.csv" {
            let mode = std::fs::metadata(dir.join(target))
                .unwrap()
                .permissions()
                .mode();
            assert_eq!(mode & 0o777, 0o600);
        }
    }
    let locked = dir.join("out/locked.csv");
    std::fs::write(&locked, "precious\n").unwrap();
    std::fs::set_permissions(&locked, std::fs::Permissions::from_mode(0o444)).unwrap();
    assert_refused(&trace(&locked), "locked.csv\": permission denied");
    assert_eq!(std::fs::read_to_string(&locked).unwrap(), "precious\n");
    symlink("loop-b", dir.join("loop-a")).unwrap();
    symlink("loop-a", dir.join("loop-b")).unwrap();
    assert_refused(
        &trace(&dir.join("loop-a")),
        "too many levels of symbolic links",
    );
    assert!(
        std::fs::symlink_metadata(dir.join("loop-a"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    // A file with two names is written in place: the rename gave the name
    // written a new file and left the other one with the old contents.
    let (named, other) = (dir.join("out/named.csv"), dir.join("out/other.csv"));
    std::fs::write(&named, "old\n").unwrap();
    std::fs::set_permissions(&named, std::fs::Permissions::from_mode(0o640)).unwrap();
    std::fs::hard_link(&named, &other).unwrap();
    let o = trace(&named);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let inode = |p: &Path| std::os::unix::fs::MetadataExt::ino(&std::fs::metadata(p).unwrap());
    assert_eq!(inode(&named), inode(&other));
    assert_eq!(std::fs::read_to_string(&other).unwrap().lines().count(), 12);
    let mode = std::fs::metadata(&other).unwrap().permissions().mode();
    assert_eq!(mode & 0o777, 0o640);
    let left: Vec<_> = std::fs::read_dir(dir.join("out"))
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|n| n.ends_with(".tmp"))
        .collect();
    assert!(left.is_empty(), "{left:?}");
}

/// A hard-linked file the writer may write but does not own (a shared
/// trace, group- or world-writable) is written in place, its owner and
/// mode kept: `fs::copy` truncated it, then failed to set its mode (EPERM:
/// only the owner may), leaving every name with an empty file. Checked
/// where the test runs as root (the file root's, the run as `nobody`);
/// elsewhere it cannot make a file of another owner and passes over it.
#[cfg(unix)]
#[test]
fn a_hard_linked_trace_of_another_owner_is_written_in_place() {
    use std::os::unix::fs::{MetadataExt, PermissionsExt};
    use std::os::unix::process::CommandExt;
    let (dir, scenario) = short_run("trace-shared");
    // Only root can make a file of another owner.
    if std::fs::metadata(&scenario).unwrap().uid() != 0 {
        return;
    }
    // `nobody` makes its temporary file beside the trace, and reads the rest.
    for (p, mode) in [(&*dir, 0o777), (scenario.as_path(), 0o644)] {
        std::fs::set_permissions(p, std::fs::Permissions::from_mode(mode)).unwrap();
    }
    // And it must reach the binary and the scratch directory where this
    // checkout put them (not under a home directory closed to others, as a
    // clone or a TMPDIR in /root would be).
    let reaches = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(["validate", scenario.to_str().unwrap()])
        .uid(65534)
        .gid(65534)
        .output()
        .is_ok_and(|o| o.status.success());
    if !reaches {
        return;
    }
    let (shared, other) = (dir.join("shared.csv"), dir.join("other.csv"));
    std::fs::write(&shared, "old\n").unwrap();
    std::fs::set_permissions(&shared, std::fs::Permissions::from_mode(0o666)).unwrap();
    std::fs::hard_link(&shared, &other).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(["run", scenario.to_str().unwrap(), "--algo", "munav"])
        .args(["--max-steps", "10", "--trace", shared.to_str().unwrap()])
        .uid(65534)
        .gid(65534)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let m = std::fs::metadata(&other).unwrap();
    assert_eq!(m.ino(), std::fs::metadata(&shared).unwrap().ino());
    assert_eq!((m.uid(), m.mode() & 0o777), (0, 0o666));
    assert_eq!(std::fs::read_to_string(&other).unwrap().lines().count(), 12);
}

/// A trace whose reader closes its pipe (`munav run s.json --trace
/// /dev/stdout | head`) ends the run quietly with exit 0, as a closed
/// standard output ends `munav import | head`: it said `--trace
/// "/dev/stdout": Broken pipe` and exit 2. The run is long enough (40 000
/// steps, MBs of rows) that the pipe's buffer cannot hold the whole trace.
#[cfg(unix)]
#[test]
fn a_trace_whose_reader_leaves_ends_the_run_quietly() {
    use std::io::BufRead;
    use std::process::Stdio;
    let dir = scratch("trace-pipe");
    let s = &written(
        &dir,
        "far.json",
        r#"{"version": 1, "start": [0, 0], "goal": [1000, 0], "max_steps": 100000}"#,
    );
    let mut child = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(["run", s, "--algo", "munav", "--trace", "/dev/stdout"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut header = String::new();
    std::io::BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut header)
        .unwrap();
    // The reader is dropped here: the pipe is closed.
    assert!(header.starts_with("step,time,x,y,heading"), "{header:?}");
    let o = child.wait_with_output().unwrap();
    assert_eq!(
        (o.status.code(), String::from_utf8_lossy(&o.stderr).as_ref()),
        (Some(0), "")
    );
}

/// A `.scen` problem imported by the page (`importMap` with `scen` and
/// `index`, which is `GridMap::scenario_for` with `Pair::Scen`) is the
/// scenario `munav import --scen --index` prints, step budget included:
/// the budget of 50 × the problem's optimal length at full speed was the
/// CLI's alone, so a long problem on a small map timed out on the page
/// after the map's 100 000 steps where the CLI ran it for up to 2 M (found
/// by a sweep comparing the two on random maps and problems).
#[test]
fn a_scen_problem_is_the_same_scenario_in_the_cli_and_the_page() {
    use munav::scenario::import::{Kind, Options, Pair, import};
    let mut longer = 0;
    for name in ["maze", "office", "rooms"] {
        let bytes = std::fs::read(map(&format!("{name}.map"))).unwrap();
        let text = std::fs::read_to_string(map(&format!("{name}.scen"))).unwrap();
        let grid = import(Kind::MovingAi, &bytes, None, &Options::default()).unwrap();
        let problems = text.lines().filter(|l| !l.trim().is_empty()).count() - 1;
        for index in (0..problems).step_by(3) {
            let page = grid
                .scenario_for(Pair::Scen { text: &text, index })
                .unwrap();
            let o = munav(&[
                "import",
                &map(&format!("{name}.map")),
                "--scen",
                &map(&format!("{name}.scen")),
                "--index",
                &index.to_string(),
            ]);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            let cli = Scenario::from_json(&String::from_utf8_lossy(&o.stdout)).unwrap();
            assert_eq!(page, cli, "{name} problem {index}");
            // The map's own budget depends on its size only.
            let (start, goal) = grid.roomy_pair().unwrap();
            let own = grid.scenario(start, goal).unwrap().max_steps;
            if page.max_steps > own {
                longer += 1;
            }
        }
    }
    assert!(longer > 0, "some problem needs more than its map's budget");
}

/// A ROS map whose free space is narrower than the robot at the YAML's
/// `resolution` is refused naming `resolution` (the field the user can
/// change there), with `--cell` naming `cell`; both said `cell: … a cell
/// size above 0.2 m would fit it`, for a file without any cell size
/// (found by comparing `munav validate` and `munav import` on random maps).
#[test]
fn a_too_fine_ros_map_names_its_resolution() {
    let dir = scratch("too-fine");
    let yaml = &written(
        &dir,
        "tiny.yaml",
        "image: tiny.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n",
    );
    written(&dir, "tiny.pgm", "P2\n3 3\n255\n0 0 0\n0 255 0\n0 0 0\n");
    let o = munav(&["import", yaml]);
    assert_refused(&o, "resolution: at 0.1 m per cell");
    assert_refused(&o, "a resolution above 0.2 m would fit it");
    let o = munav(&["import", yaml, "--cell", "0.1"]);
    assert_refused(&o, "cell: at 0.1 m per cell");
    assert_refused(&o, "a cell size above 0.2 m would fit it");
}

/// `munav validate MAP` refuses what `munav import MAP` refuses, with the
/// same message, and accepts what it accepts: it said `ok` for maps that
/// import refused for want of a default start and goal (every cell
/// occupied, or free space narrower than the robot), and it takes the
/// importers' options (`--cell` here) to check a map as import reads it.
/// Random small maps of every density, seeded.
#[test]
fn validate_refuses_what_import_refuses() {
    let dir = scratch("agree");
    let mut draw = xorshift::xorshift64(0x9e37_79b9_7f4a_7c15);
    let mut next = move |n: u64| draw() % n;
    let (mut ok, mut refused) = (0, 0);
    for k in 0..36 {
        let (w, h) = (1 + next(9), 1 + next(9));
        let density = next(5);
        let mut text = format!("type octile\nheight {h}\nwidth {w}\nmap\n");
        for _ in 0..h {
            for _ in 0..w {
                text.push(if next(8) < density * 2 { '@' } else { '.' });
            }
            text.push('\n');
        }
        let path = &written(&dir, &format!("m{k}.map"), &text);
        let cell = ["1", "0.3", "0.1"][k % 3];
        let import = munav(&["import", path, "--cell", cell]);
        let validate = munav(&["validate", path, "--cell", cell]);
        assert_eq!(
            import.status.success(),
            validate.status.success(),
            "{text}--cell {cell}: import {:?}, validate {:?}",
            String::from_utf8_lossy(&import.stderr),
            String::from_utf8_lossy(&validate.stdout),
        );
        if import.status.success() {
            ok += 1;
            let said = String::from_utf8_lossy(&validate.stdout);
            assert!(
                said.starts_with("ok: ") && said.contains("default start cell ("),
                "{said}"
            );
        } else {
            refused += 1;
            assert_refused(&validate, "");
            assert_eq!(import.stderr, validate.stderr, "{text}--cell {cell}");
        }
    }
    assert!(ok > 5 && refused > 5, "ok {ok}, refused {refused}");
    // Every cell occupied: refused by both, naming the map.
    let full = written(
        &dir,
        "full.map",
        "type octile\nheight 2\nwidth 3\nmap\n@@@\n@@@\n",
    );
    let o = munav(&["validate", &full]);
    assert_refused(&o, "map: every cell is occupied");
    // A .scen alone says what was checked.
    let o = munav(&["validate", &map("maze.scen")]);
    assert!(
        String::from_utf8_lossy(&o.stdout).contains("not checked against a map"),
        "{o:?}"
    );
}

/// Found by sweeping the map commands with hostile files and options
/// (before → now): a `.scen` written for another map of the same size ran
/// its problems on this one without a word → refused naming both maps
/// (compared by file name without the extension, so `office.png` takes
/// `office.scen`'s `office.map`); `--cell -1` was `unexpected argument
/// '-1'` and `--cell abc` `invalid float literal` (Rust's words) → the
/// option's own check, before the file is read (it named the file, as if
/// the file were at fault); `--index 0e3` was `invalid digit found in
/// string` → read as the whole number it is.
#[test]
fn scen_for_another_map_and_option_values_found_by_sweeping() {
    let dir = scratch("sweep");
    let small = &written(
        &dir,
        "small.map",
        "type octile\nheight 1\nwidth 3\nmap\n...\n",
    );
    let other = &written(
        &dir,
        "other.scen",
        "version 1\n0\tmaps/dao/other.map\t3\t1\t0\t0\t2\t0\t2\n",
    );
    let needle = r#"problem 0 is for the map "maps/dao/other.map", not "small.map""#;
    assert_refused(&munav(&["scen", small, other]), needle);
    assert_refused(
        &munav(&["import", small, "--scen", other, "--index", "0"]),
        needle,
    );
    // The same map under another format's extension, or another directory.
    let same = written(
        &dir,
        "same.scen",
        "version 1\n0\tsub\\Small.MAP\t3\t1\t0\t0\t2\t0\t2\n",
    );
    let o = munav(&["scen", small, &same]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // A map file name written decomposed (NFD, as macOS writes names) is
    // the composed (NFC) name a .scen gives: refused as `not
    // "ra\u{308}ume.map"` before.
    let decomposed = written(
        &dir,
        "ra\u{308}ume.map",
        "type octile\nheight 1\nwidth 3\nmap\n...\n",
    );
    let composed = written(
        &dir,
        "composed.scen",
        "version 1\n0\tR\u{e4}ume.map\t3\t1\t0\t0\t2\t0\t2\n",
    );
    let o = munav(&["scen", &decomposed, &composed]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = munav(&["import", &decomposed, "--scen", &composed, "--index", "0"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = munav(&["import", small, "--start", "0e0,0", "--goal", "2,0.0"]);
    assert!(
        o.status.success(),
        "--start 0e0,0: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    let o = munav(&["import", small, "--scen", &same, "--index", "0e3"]);
    assert!(
        o.status.success(),
        "--index 0e3: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    for (args, needle) in [
        (
            vec!["import", "/nonexistent.map", "--cell", "-1"],
            "--cell: must be a number > 0 (got -1)",
        ),
        (
            vec!["validate", "/nonexistent.map", "--threshold", "NaN"],
            "--threshold: must be in (0, 1] (got NaN)",
        ),
        (
            vec!["import", small, "--cell", "abc"],
            r#"'--cell <M>': must be a number (got "abc")"#,
        ),
        (
            vec!["scen", small, other, "--every", "0"],
            r#"must be a whole number ≥ 1 (got "0")"#,
        ),
        (
            vec!["scen", small, other, "--max-steps", "-5"],
            r#"must be a whole number in [1, 10000000] (got "-5")"#,
        ),
        // Was clap's `unexpected argument '-1' found`.
        (
            vec!["import", small, "--start", "-1,0", "--goal", "2,0"],
            r#"'--start <C,R>': "-1" is not a cell index (a whole number ≥ 0)"#,
        ),
        (
            vec!["import", small, "--start", "0,0", "--goal", "2,-0.5"],
            r#"'--goal <C,R>': "-0.5" is not a cell index (a whole number ≥ 0)"#,
        ),
        // A missing value is named: `--goal` was taken as the start and
        // clap said `unexpected argument '2,0' found`.
        (
            vec!["import", small, "--start", "--goal", "2,0"],
            "a value is required for '--start <C,R>' but none was supplied",
        ),
        (
            vec!["import", small, "--goal", "--start", "0,0"],
            "a value is required for '--goal <C,R>' but none was supplied",
        ),
        (
            vec!["import", small, "--start=-1,0", "--goal", "2,0"],
            r#"'--start <C,R>': "-1" is not a cell index (a whole number ≥ 0)"#,
        ),
        // Was `≥ 0`, which 0 then is not.
        (
            vec!["scen", small, other, "--every", "-3"],
            r#"must be a whole number ≥ 1 (got "-3")"#,
        ),
        (
            vec!["scen", small, other, "--limit", "0"],
            r#"'--limit <N>': must be a whole number ≥ 1 (got "0")"#,
        ),
    ] {
        assert_refused(&munav(&args), needle);
    }
}

/// `munav scen --limit N` runs the first N problems selected (after
/// `--buckets` and `--every`), a trial of a large `.scen` file, and the
/// report says how many of the file's problems ran.
#[test]
fn scen_limit_runs_the_first_problems_selected() {
    let (m, s) = (map("rooms.map"), map("rooms.scen"));
    let count = |args: &[&str]| {
        let mut all = vec!["scen", &m, &s, "--json"];
        all.extend_from_slice(args);
        let o = munav(&all);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let rows: Vec<serde_json::Value> = serde_json::from_slice(&o.stdout).unwrap();
        let all = rows.iter().find(|r| r["bucket"].is_null()).unwrap();
        all["problems"].as_u64().unwrap()
    };
    let every = count(&[]);
    assert!(every > 5, "{every}");
    assert_eq!(count(&["--limit", "5"]), 5);
    assert_eq!(count(&["--limit", "1e9"]), every);
    assert_eq!(count(&["--every", "3", "--limit", "2"]), 2);
    assert_eq!(count(&["--buckets", "1-2", "--limit", "3"]), 3);
    let o = munav(&["scen", &m, &s, "--limit", "3"]);
    assert!(o.status.success());
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(
        text.starts_with(&format!("3 of the {every} problems of ")),
        "{text}"
    );
}

/// A `.scen` whose optimal length is longer than any path on its map
/// (`1e308`: every ratio 0, the step budget at the format's limit) is
/// refused naming the entry, by `munav scen` and `munav import --scen`, and
/// so is one shorter than the straight line (by `validate` too); one
/// without problems says so, not `no problem selected (check --buckets
/// and --every …)` (found by sweeping `munav scen`).
#[test]
fn a_scen_with_an_impossible_optimal_length_or_no_problem_is_refused() {
    let dir = scratch("optimal");
    let small = &written(
        &dir,
        "small.map",
        "type octile\nheight 1\nwidth 3\nmap\n...\n",
    );
    for (optimal, ok) in [("1e308", false), ("3", true), ("3.1", false), ("2", true)] {
        let scen = &written(
            &dir,
            &format!("o{optimal}.scen"),
            format!("version 1\n0\tsmall.map\t3\t1\t0\t0\t2\t0\t{optimal}\n"),
        );
        for o in [
            munav(&["scen", small, scen]),
            munav(&["import", small, "--scen", scen, "--index", "0"]),
        ] {
            if ok {
                assert!(
                    o.status.success(),
                    "{optimal}: {}",
                    String::from_utf8_lossy(&o.stderr)
                );
            } else {
                assert_refused(&o, "scen entry 0: optimal length");
            }
        }
    }
    // Shorter than the straight line: 0 between distinct cells made each
    // ratio 1; `validate` of the .scen alone says it too.
    let short = &written(
        &dir,
        "short.scen",
        "version 1\n0\tsmall.map\t3\t1\t0\t0\t2\t0\t0\n",
    );
    for o in [
        munav(&["scen", small, short]),
        munav(&["import", small, "--scen", short, "--index", "0"]),
        munav(&["validate", short]),
    ] {
        assert_refused(
            &o,
            "short.scen\": line 2: optimal length 0 is shorter than the straight line from start (0, 0) to goal (2, 0), 2 cells",
        );
    }
    // Without problems: `validate` said `ok: 0 problems`, which `scen`
    // then refused.
    let empty = written(&dir, "empty.scen", "version 1\n");
    for o in [
        munav(&["scen", small, &empty]),
        munav(&["validate", &empty]),
    ] {
        assert_refused(&o, "empty.scen\": no problems");
    }
}

/// A map on whose cells the robot fits nowhere (`--cell 1e-300`: every
/// cell far smaller than the robot) is refused before any run, with
/// `munav import`'s message naming the cell size that would fit; it ran
/// every problem and reported each as invalid (`import` with a start and
/// goal said only that the start is too close to a wall). The bound is safe: a plus
/// of free cells that holds the robot's disc at its centre, though not the
/// square block `import` asks of a default start, is still run.
#[test]
fn scen_refuses_a_map_the_robot_fits_nowhere_before_running() {
    let (m, s) = (map("rooms.map"), map("rooms.scen"));
    for cell in ["1e-300", "0.01"] {
        assert_refused(
            &munav(&["scen", &m, &s, "--cell", cell]),
            "rooms.map\": cell: at ",
        );
        let o = munav(&["scen", &m, &s, "--cell", cell]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.contains("is not wider than the robot"), "{err}");
    }
    let o = munav(&["scen", &m, &s, "--cell", "0.04", "--limit", "2"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // `import` with a start and goal, or a .scen problem, says the same:
    // it said `start: start position is closer to the arena walls than the
    // robot radius`. The suggested size is rounded up (0.015384615384615385).
    for given in [
        vec!["--start", "2,2", "--goal", "20,20"],
        vec!["--scen", &s, "--index", "0"],
    ] {
        let mut args = vec!["import", &m, "--cell", "0.001"];
        args.extend(given);
        assert_refused(
            &munav(&args),
            "cell: at 0.001 m per cell the widest free space (13 × 13 cells, 0.013 m) is not wider than the robot (0.2 m across): a cell size above 0.0154 m would fit it",
        );
    }
    // Where the robot fits somewhere, a start or goal too near a wall is
    // named with its cell and its centre's distance from the wall (it was
    // `start: start position is closer to the arena walls than the robot
    // radius`, no cell).
    assert_refused(
        &munav(&[
            "import", &m, "--cell", "0.04", "--start", "2,2", "--goal", "20,20",
        ]),
        "start: cell (2, 2) is too close to a wall for the robot: its centre is 0.06 m from one, within the robot's radius (0.1 m; row 0 at the top)",
    );
    assert_refused(
        &munav(&[
            "import", &m, "--cell", "0.04", "--start", "5,5", "--goal", "1,1",
        ]),
        "goal: cell (1, 1) is too close to a wall for the robot: its centre is 0.02 m from one",
    );
    let dir = scratch("plus");
    let plus = &written(
        &dir,
        "plus.map",
        "type octile\nheight 7\nwidth 7\nmap\n@@@@@@@\n@@...@@\n@.....@\n@.....@\n@.....@\n@@...@@\n@@@@@@@\n",
    );
    let scen = &written(
        &dir,
        "plus.scen",
        "version 1\n0\tplus.map\t7\t7\t3\t3\t3\t3\t0\n",
    );
    // 0.05 m cells: the robot (0.1 m radius) spans 2 cells from the centre,
    // the plus's corners are 2.1 cells away.
    assert_refused(
        &munav(&["import", plus, "--cell", "0.05"]),
        "is not wider than the robot",
    );
    let o = munav(&["scen", plus, scen, "--cell", "0.05", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let rows: Vec<serde_json::Value> = serde_json::from_slice(&o.stdout).unwrap();
    let all = rows.iter().find(|r| r["bucket"].is_null()).unwrap();
    assert_eq!(
        (all["reached"].as_u64(), all["errors"].as_u64()),
        (Some(1), Some(0))
    );
}

/// A map file given where a scenario is read (`munav run`, `munav
/// validate` of a file without a map extension) says what it is and which
/// command reads it, instead of serde_json's `expected ident at line 1
/// column 2` (a `.map`), `expected value` (YAML, `.scen`) or `not UTF-8
/// text` (PNG, PGM); the command given works. A JSON scenario under a map's
/// name still runs, and a map option given to `validate` with a scenario
/// is refused rather than ignored.
#[test]
fn a_map_option_the_file_does_not_read_is_refused_not_ignored() {
    // Each option with a kind that reads it (accepted) and those that
    // would ignore it (refused, naming the option and both kinds).
    let picture = "a picture (.pgm, .png)";
    for (option, reads, ignores, wanted) in [
        (
            &["--threshold", "0.3"][..],
            "rooms.png",
            &["rooms.map", "rooms.yaml"][..],
            picture,
        ),
        (
            &["--invert"],
            "rooms.pgm",
            &["rooms.map", "rooms.yaml"],
            picture,
        ),
        (
            &["--unknown-free"],
            "rooms.yaml",
            &["rooms.map", "rooms.png"],
            "a ROS map (.yaml)",
        ),
    ] {
        for command in ["validate", "import"] {
            let path = map(reads);
            let mut args = vec![command, &path];
            args.extend_from_slice(option);
            let o = munav(&args);
            assert!(
                o.status.success(),
                "{args:?}: {}",
                String::from_utf8_lossy(&o.stderr)
            );
            for file in ignores {
                let path = map(file);
                let mut args = vec![command, &path];
                args.extend_from_slice(option);
                assert_refused(
                    &munav(&args),
                    &format!("{}: is for {wanted}, and {path:?} is read as ", option[0]),
                );
            }
        }
    }
    // A .scen is read alone by `validate`: every map option is refused.
    let scen = map("rooms.scen");
    for option in [
        &["--cell", "0.5"][..],
        &["--threshold", "0.3"],
        &["--unknown-free"],
    ] {
        let mut args = vec!["validate", &scen];
        args.extend_from_slice(option);
        assert_refused(
            &munav(&args),
            &format!(
                "{}: is for a map file, and {scen:?} is a MovingAI .scen",
                option[0]
            ),
        );
    }
    let o = munav(&["validate", &scen]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn a_map_given_as_a_scenario_says_what_it_is() {
    let dir = scratch("not-a-scenario");
    for (file, what, kind) in [
        ("rooms.map", "a MovingAI map", "movingai"),
        ("rooms.png", "a PNG picture", "image"),
        ("rooms.pgm", "a PGM picture", "image"),
        ("rooms.yaml", "a ROS map YAML", "ros"),
    ] {
        let path = map(file);
        let needle = format!("{what}, not a scenario (JSON): `munav import {path:?}` makes");
        assert_refused(&munav(&["run", &path, "--algo", "munav"]), &needle);
        // Without its extension: `import` reads it by its content.
        let bare = dir.join(file.replace('.', "-"));
        std::fs::copy(&path, &bare).unwrap();
        let bare = bare.to_str().unwrap();
        let needle = format!("`munav import {bare:?}` makes");
        assert_refused(&munav(&["run", bare, "--algo", "munav"]), &needle);
        // The command works, and `validate` reads it as `import` does (a
        // YAML's image is not beside the copy).
        if kind == "ros" {
            assert_refused(&munav(&["validate", bare]), "image: ");
        } else {
            for command in ["import", "validate"] {
                let o = munav(&[command, bare]);
                assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            }
        }
        // With the extension of another kind, or `.scen`: `--kind` says it.
        for (ext, ext_kind) in [("png", "image"), ("map", "movingai"), ("scen", "")] {
            if ext_kind == kind {
                continue;
            }
            let named = dir.join(format!("{}.{ext}", file.replace('.', "-")));
            std::fs::copy(&path, &named).unwrap();
            let named = named.to_str().unwrap();
            let needle = format!("`munav import --kind {kind} {named:?}` makes");
            assert_refused(&munav(&["run", named, "--algo", "munav"]), &needle);
        }
    }
    assert_refused(
        &munav(&["run", &map("rooms.scen"), "--algo", "munav"]),
        "a MovingAI .scen file of problems on a map, not a scenario (JSON): `munav scen MAP",
    );
    // The map and the .scen swapped: said so, not "unknown map format".
    let (rooms_map, rooms_scen) = (map("rooms.map"), map("rooms.scen"));
    for args in [
        vec!["scen", &rooms_scen, &rooms_map],
        vec!["import", &rooms_scen],
    ] {
        assert_refused(
            &munav(&args),
            &format!(
                "{rooms_scen:?}: a MovingAI .scen file where the map is expected (`munav scen MAP SCEN`"
            ),
        );
    }
    // A scenario named like a map runs; map options on it are refused.
    let scenario = &written(
        &dir,
        "scenario.map",
        r#"{"version": 1, "start": [0, 0], "goal": [2, 0]}"#,
    );
    let o = munav(&["run", scenario, "--algo", "munav"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let json = dir.join("s.json");
    std::fs::copy(scenario, &json).unwrap();
    let json = json.to_str().unwrap();
    assert!(munav(&["validate", json]).status.success());
    for option in [
        &["--cell", "0.5"][..],
        &["--invert"],
        &["--threshold", "0.3"],
        // The default's value, given: still a map option.
        &["--threshold", "0.5"],
    ] {
        let mut args = vec!["validate", json];
        args.extend_from_slice(option);
        assert_refused(
            &munav(&args),
            &format!(
                "{}: is for a map file, and {json:?} is read as a scenario",
                option[0]
            ),
        );
    }
}

/// `munav ARGS` in `dir` with `input` on standard input.
fn munav_fed(dir: &Path, input: &[u8], args: &[&str]) -> Output {
    use std::io::Write;
    let mut child = Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(args)
        .current_dir(dir)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    let mut stdin = child.stdin.take().unwrap();
    // A refusal may come before the input is read: a closed pipe is fine.
    let _ = stdin.write_all(input);
    drop(stdin);
    child.wait_with_output().unwrap()
}

/// A map or `.scen` given as `-` is read from standard input, as `run -`
/// reads a scenario (`cat m.map | munav import - --kind movingai` said
/// `"-": No such file or directory`): the same scenario as from the file;
/// a `.scen` is then not checked against a map name; a ROS map's image is
/// read from the current directory; both files as `-` are refused.
#[test]
fn a_map_or_scen_from_standard_input() {
    let rooms = std::fs::read(map("rooms.map")).unwrap();
    let scen = std::fs::read(map("rooms.scen")).unwrap();
    let dir = Path::new(MAPS);
    let from_file = munav(&[
        "import",
        &map("rooms.map"),
        "--scen",
        &map("rooms.scen"),
        "--index",
        "3",
    ]);
    assert!(from_file.status.success());
    for o in [
        munav_fed(
            dir,
            &rooms,
            &[
                "import",
                "-",
                "--kind",
                "movingai",
                "--scen",
                "rooms.scen",
                "--index",
                "3",
            ],
        ),
        munav_fed(
            dir,
            &scen,
            &["import", "rooms.map", "--scen", "-", "--index", "3"],
        ),
    ] {
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        assert_eq!(o.stdout, from_file.stdout);
    }
    let o = munav_fed(
        dir,
        &rooms,
        &[
            "scen",
            "-",
            "rooms.scen",
            "--kind",
            "movingai",
            "--limit",
            "2",
            "--json",
        ],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // The report names a file read from standard input so (it said `of
    // rooms.scen on -`).
    let o = munav_fed(
        dir,
        &rooms,
        &[
            "scen",
            "-",
            "rooms.scen",
            "--kind",
            "movingai",
            "--limit",
            "1",
        ],
    );
    let report = String::from_utf8_lossy(&o.stdout);
    assert!(
        report.starts_with("1 of the 24 problems of rooms.scen on standard input (44 × 32 cells"),
        "{report}"
    );
    let yaml = std::fs::read(map("rooms.yaml")).unwrap();
    let o = munav_fed(dir, &yaml, &["validate", "-", "--kind", "ros"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("ok: 44 × 32 cells"));
    assert_refused(
        &munav_fed(dir, &rooms, &["scen", "-", "-", "--kind", "movingai"]),
        "MAP and SCEN are both `-`",
    );
    assert_refused(
        &munav_fed(
            dir,
            &rooms,
            &[
                "import", "-", "--kind", "movingai", "--scen", "-", "--index", "0",
            ],
        ),
        "FILE and --scen are both `-`",
    );
}

/// A picture read as a text format (its extension, or `--kind`) says what
/// it was read as and why: it said only `not UTF-8 text (…)`. A text map
/// refused for anything else does not, even when its message quotes those
/// words (a file name, a header value): the suffix was chosen by looking
/// for them in the message.
#[test]
fn a_picture_read_as_a_text_map_says_what_it_was_read_as() {
    let dir = scratch("read-as");
    let fake = dir.join("rooms.map");
    std::fs::copy(map("rooms.png"), &fake).expect("copy the picture");
    let fake = fake.to_string_lossy().into_owned();
    let png = map("rooms.png");
    for (args, expected) in [
        (
            vec!["import", fake.as_str()],
            "it was read as a MovingAI map (from its extension)",
        ),
        (
            vec!["import", png.as_str(), "--kind", "ros"],
            "it was read as a ROS map YAML (from --kind)",
        ),
        (
            vec!["validate", png.as_str(), "--kind", "movingai"],
            "it was read as a MovingAI map (from --kind)",
        ),
    ] {
        let o = munav(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(
            err.contains("not UTF-8 text") && err.contains(expected),
            "{args:?}: {err}"
        );
    }
    let named = written(&dir, "not UTF-8 text.map", "type octile\nheight 1\n");
    let quoting = written(
        &dir,
        "q.map",
        "type not UTF-8 text\nheight 1\nwidth 1\nmap\n.\n",
    );
    for file in [named, quoting] {
        let o = munav(&["import", &file]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert!(
            err.contains("not UTF-8 text") && !err.contains("it was read as"),
            "{file}: {err}"
        );
    }
}

/// A map whose name does not say its format (`-`, a name without a map
/// extension) is read by its first bytes, as `munav run` names a map given
/// as a scenario: `import -` without `--kind` said `"-": unknown map
/// format`. The same scenario as from the named file, for each format;
/// a `.scen` or other bytes are refused, and an option another kind reads
/// is refused for the kind the bytes say.
#[test]
fn a_map_without_a_telling_name_is_read_by_its_content() {
    let dir = Path::new(MAPS);
    let bare = scratch("sniffed");
    for file in ["rooms.map", "rooms.png", "rooms.pgm", "rooms.yaml"] {
        let bytes = std::fs::read(map(file)).unwrap();
        // A copy without its extension (a YAML's image is not beside it).
        let copy = (file != "rooms.yaml").then(|| {
            let copy = bare.join(file.replace('.', "-"));
            std::fs::copy(map(file), &copy).unwrap();
            copy
        });
        // `validate -` checks it as a map, as `validate FILE` does: it said
        // `a MovingAI map, not a scenario (JSON)`.
        for command in ["import", "validate"] {
            let named = munav(&[command, &map(file)]);
            assert!(named.status.success(), "{command} {file}");
            let fed = munav_fed(dir, &bytes, &[command, "-"]);
            let bare_name = copy
                .as_ref()
                .map(|c| munav(&[command, c.to_str().unwrap()]));
            for o in std::iter::once(&fed).chain(bare_name.as_ref()) {
                assert!(
                    o.status.success(),
                    "{command} {file}: {}",
                    String::from_utf8_lossy(&o.stderr)
                );
                assert_eq!(o.stdout, named.stdout, "{command} {file}");
            }
        }
    }
    // A .scen and a scenario on standard input, and the map options a
    // map read from it does not read.
    let o = munav_fed(
        dir,
        &std::fs::read(map("rooms.scen")).unwrap(),
        &["validate", "-"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).starts_with("ok: "));
    let o = munav_fed(
        dir,
        b"{\"version\": 1, \"start\": [0, 0], \"goal\": [1, 0]}",
        &["validate", "-"],
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(String::from_utf8_lossy(&o.stdout), "ok: 0 obstacles\n");
    // A path that can be read only once (`/dev/stdin` fed by a pipe, as
    // `<(munav preset blocks)` is): read once, not its first bytes and then
    // the rest (a scenario said `the scenario text is empty`, a map `the
    // file is empty`).
    if Path::new("/dev/stdin").exists() {
        let checked = munav(&["validate", &map("rooms.map")]);
        for (input, expected) in [
            (
                &b"{\"version\": 1, \"start\": [0, 0], \"goal\": [1, 0]}"[..],
                &b"ok: 0 obstacles\n"[..],
            ),
            (&std::fs::read(map("rooms.map")).unwrap(), &checked.stdout),
        ] {
            let o = munav_fed(dir, input, &["validate", "/dev/stdin"]);
            assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
            assert_eq!(o.stdout, expected);
        }
        // Nor is its name compared with a .scen's map name, as `-`'s is not
        // (it was `not "stdin"`, or `not "63"` for `<(…)`).
        let rooms = std::fs::read(map("rooms.map")).unwrap();
        let scen = map("rooms.scen");
        let o = munav_fed(dir, &rooms, &["scen", "/dev/stdin", &scen, "--limit", "1"]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    assert_refused(
        &munav_fed(
            dir,
            &std::fs::read(map("rooms.map")).unwrap(),
            &["validate", "-", "--invert"],
        ),
        "--invert: is for a picture",
    );
    let rooms = std::fs::read(map("rooms.map")).unwrap();
    let o = munav_fed(dir, &rooms, &["scen", "-", "rooms.scen", "--limit", "1"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_refused(
        &munav_fed(dir, &rooms, &["import", "-", "--threshold", "0.3"]),
        "--threshold: is for a picture",
    );
    assert_refused(
        &munav_fed(dir, b"{\"version\": 1}", &["import", "-"]),
        "\"-\": unknown map format (not a MovingAI map, ROS map YAML, PGM or PNG by its name or its content; --kind names it)",
    );
    let scen = std::fs::read(map("rooms.scen")).unwrap();
    assert_refused(
        &munav_fed(dir, &scen, &["import", "-"]),
        "\"-\": a MovingAI .scen file where the map is expected",
    );
}
