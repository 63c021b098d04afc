//! The experiment harness (issue 6): Ω on hand-checked step counts, the
//! `experiments --quick --json` output, and SVG figures that parse as XML.

#![cfg(not(target_arch = "wasm32"))]
#![expect(clippy::panic, reason = "a test fails by panicking")]

use munav::analysis::experiments::{self, CaseSteps};
use munav::control::Algorithm;

fn case(munav: Option<u64>, left: Option<u64>, right: Option<u64>) -> CaseSteps {
    CaseSteps {
        munav,
        bug2_left: left,
        bug2_right: right,
    }
}

#[test]
fn case_omega_mediates_bug2_left_and_right() {
    // ω_Bug2 = (100 + 60) / 2 = 80, so Ω = 80 / 80.
    assert_eq!(
        experiments::case_omega(&case(Some(80), Some(100), Some(60))),
        Some(1.0)
    );
    // 30 / ((40 + 20) / 2) = 1.
    assert_eq!(
        experiments::case_omega(&case(Some(30), Some(40), Some(20))),
        Some(1.0)
    );
    assert_eq!(
        experiments::case_omega(&case(Some(50), Some(100), Some(100))),
        Some(0.5)
    );
    // Any run that did not reach the goal leaves the case without Ω.
    assert_eq!(
        experiments::case_omega(&case(None, Some(10), Some(10))),
        None
    );
    assert_eq!(
        experiments::case_omega(&case(Some(10), None, Some(10))),
        None
    );
    assert_eq!(
        experiments::case_omega(&case(Some(10), Some(10), None)),
        None
    );
}

#[test]
fn row_omega_on_a_hand_checked_family() {
    // Four cases with known step counts:
    //   1. µNav 80,  Bug2 100 / 60   → Ω = 80 / 80   = 1.0
    //   2. µNav 50,  Bug2 100 / 100  → Ω = 50 / 100  = 0.5
    //   3. µNav timed out, Bug2 40 / 40 → no Ω, µNav failure
    //   4. µNav 30,  Bug2 left timed out, right 20 → no Ω, one Bug2 failure
    //   5. µNav 90,  Bug2 30 / 90    → Ω = 90 / 60   = 1.5
    let cases = [
        case(Some(80), Some(100), Some(60)),
        case(Some(50), Some(100), Some(100)),
        case(None, Some(40), Some(40)),
        case(Some(30), None, Some(20)),
        case(Some(90), Some(30), Some(90)),
    ];
    let s = experiments::row_stats(&cases);
    // Mean of the per-case ratios (1.0 + 0.5 + 1.5) / 3, not a ratio of sums
    // (which would be 220 / 240).
    let omega = s.omega.unwrap_or(f64::NAN);
    assert!((omega - 1.0).abs() < 1e-12, "Ω = {omega}");
    assert!((s.omega_std - 0.5).abs() < 1e-12, "sd = {}", s.omega_std);
    assert_eq!(s.cases, 5);
    assert_eq!(s.cases_in_omega, 3);
    // Timeouts are counted, not dropped: µNav solved 4 of 5 cases, Bug2 9 of
    // its 10 runs.
    assert!((s.munav_success - 0.8).abs() < 1e-12);
    assert!((s.bug2_success - 0.9).abs() < 1e-12);
}

#[test]
fn row_without_any_complete_case_has_no_omega() {
    let s = experiments::row_stats(&[case(None, Some(5), Some(5))]);
    assert_eq!(s.omega, None);
    assert_eq!(s.cases, 1);
    assert_eq!(s.munav_success, 0.0);
    assert_eq!(s.bug2_success, 1.0);
}

#[test]
fn every_row_sweeps_valid_preset_parameters() {
    // Checked against the presets' parameter specs (generating every full
    // sweep's scenario would take minutes in a debug build).
    for mode in [experiments::Mode::Quick, experiments::Mode::Full] {
        for row in experiments::rows(mode) {
            assert!(!row.cases.is_empty(), "{} has no case", row.id);
            let preset = munav::scenario::presets::presets()
                .iter()
                .find(|p| p.name == row.family);
            let Some(preset) = preset else {
                panic!("{}: no preset {}", row.id, row.family);
            };
            for params in &row.cases {
                assert!(params.iter().any(|(k, _)| k == row.trend), "{}", row.id);
                for (k, v) in params {
                    let spec = preset.params.iter().find(|s| s.name == k);
                    let Some(spec) = spec else {
                        panic!("{}: {} has no parameter {k}", row.id, row.family);
                    };
                    assert!(*v >= spec.min && *v <= spec.max, "{}: {k} = {v}", row.id);
                    assert!(!spec.integer || v.fract() == 0.0, "{}: {k} = {v}", row.id);
                }
            }
        }
    }
    // And the quick sweeps do generate.
    for row in experiments::rows(experiments::Mode::Quick) {
        for params in &row.cases {
            let s = munav::scenario::presets::generate(row.family, params);
            assert!(s.is_ok(), "{} {params:?}: {s:?}", row.id);
        }
    }
}

fn parse_svg(text: &str) -> roxmltree::Document<'_> {
    match roxmltree::Document::parse(text) {
        Ok(doc) => doc,
        Err(e) => panic!("SVG is not well-formed XML: {e}"),
    }
}

fn count(doc: &roxmltree::Document<'_>, tag: &str) -> usize {
    doc.descendants()
        .filter(|n| n.tag_name().name() == tag)
        .count()
}

/// The polylines of a chart's series: plotters draws the axes and the tick
/// marks as polylines too, in the axis colour.
fn series_lines(doc: &roxmltree::Document<'_>) -> usize {
    doc.descendants()
        .filter(|n| n.tag_name().name() == "polyline")
        .filter(|n| {
            n.attribute("stroke")
                .is_some_and(|s| !s.eq_ignore_ascii_case("#333333"))
        })
        .count()
}

#[test]
fn trajectory_figure_is_well_formed_svg() -> Result<(), munav::ScenarioError> {
    let s = munav::scenario::presets::generate("blocks", &[("n".to_string(), 1.0)])?;
    let traces: Vec<experiments::Trace> = experiments::COMPARED
        .iter()
        .map(|a| experiments::trace(&s, *a, 20_000, &[]).0)
        .collect();
    assert!(traces.iter().all(|t| t.record.reached), "{traces:?}");
    let panels: Vec<_> = traces.iter().map(|t| (&s, t)).collect();
    let text = experiments::trajectory_figure("blocks <n=1> & \"quotes\"", &panels);
    let doc = parse_svg(&text);
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "svg");
    assert_eq!(
        root.tag_name().namespace(),
        Some("http://www.w3.org/2000/svg")
    );
    // One trajectory per algorithm, each with its recorded points.
    let polylines: Vec<_> = doc
        .descendants()
        .filter(|n| n.tag_name().name() == "polyline")
        .collect();
    assert_eq!(polylines.len(), 3);
    for p in polylines {
        let points = p.attribute("points").unwrap_or("");
        assert!(points.split(' ').count() > 10, "{points}");
    }
    // The title survives escaping.
    assert!(
        doc.descendants()
            .any(|n| n.text() == Some("blocks <n=1> & \"quotes\""))
    );
    Ok(())
}

#[test]
fn detector_figure_plots_every_channel() {
    let s = experiments::fig4a_scene();
    let (text, trace) = experiments::detector_figure(
        "Fig. 4(a)",
        &s,
        40_000,
        Some(experiments::Ablation::NormalLawOnly),
    );
    assert!(trace.record.reached, "{:?}", trace.record);
    assert_eq!(trace.times.len(), trace.path.len());
    let doc = parse_svg(&text);
    // The two trajectories (µNav, the normal law alone), α̂, α, αub, β
    // and UL.
    assert!(series_lines(&doc) >= 7);
    // The normal law alone does not get out of the U.
    assert!(
        doc.descendants().any(|n| {
            n.text().is_some_and(|t| {
                t.starts_with("grey dashed: normal law (4) alone, UL fixed: timeout")
            })
        }),
        "{text}"
    );
    // The legend (plotters writes a text on its own line: trimmed).
    for label in ["α̂ (10)", "α (Alg. 1)", "αub (13)", "β (16)", "UL (Rule 3)"] {
        assert!(
            doc.descendants()
                .any(|n| n.text().map(str::trim) == Some(label)),
            "{label}"
        );
    }
}

#[test]
fn fig4b_gap_is_closed_at_ul0_and_open_at_ul_max() {
    let s = experiments::fig4b_scene();
    assert!(s.validate().is_ok());
    let p = munav::control::munav::Params::default();
    // U at the centre of the gap: the closest obstacle is a wall end at half
    // the gap's width.
    let world = s.world();
    let Some(munav::scenario::Obstacle::Wall { points, .. }) = s.obstacles.first() else {
        panic!("the ring is one wall");
    };
    let (a, b) = (points[0], points[points.len() - 1]);
    let mid = nalgebra::Point2::new(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]));
    let rho = world.clearance(mid);
    let u = munav::control::munav::potential(rho, p.rho_max);
    assert!(u > p.ul0 && u < p.ul_max, "U = {u} in the gap");
    // Bug2, which follows boundaries closer than µNav, gets in at once.
    let r = experiments::run_one(&s, Algorithm::Bug2Left, 40_000);
    assert!(r.reached, "{r:?}");
}

fn munav_bin(args: &[&str]) -> std::process::Output {
    match std::process::Command::new(env!("CARGO_BIN_EXE_munav"))
        .args(args)
        .output()
    {
        Ok(o) => o,
        Err(e) => panic!("cannot run munav: {e}"),
    }
}

/// The path of a scratch folder `name` in Cargo's temporary directory for
/// an `--out` option, with nothing there (whatever a previous run left is
/// removed), and the path as the option's text.
fn scratch_out(name: &str) -> (std::path::PathBuf, String) {
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_file(&out);
    let Some(dir) = out.to_str().map(str::to_owned) else {
        panic!("temporary path is not UTF-8");
    };
    (out, dir)
}

/// Runs `munav experiments --quick --family <family> --json` into a fresh
/// temporary folder `<folder>`; returns the folder, the JSON lines on
/// stdout, parsed, and stdout itself.
fn quick_json(family: &str, folder: &str) -> (std::path::PathBuf, Vec<serde_json::Value>, String) {
    let (out, dir) = scratch_out(folder);
    let o = munav_bin(&[
        "experiments",
        "--quick",
        "--family",
        family,
        "--json",
        "--out",
        &dir,
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    let stdout = String::from_utf8_lossy(&o.stdout).into_owned();
    let rows = stdout
        .lines()
        .map(|l| match serde_json::from_str(l) {
            Ok(v) => v,
            Err(e) => panic!("not JSON: {l}: {e}"),
        })
        .collect();
    (out, rows, stdout)
}

#[test]
fn quick_json_on_one_family_has_every_field() {
    let (out, rows, stdout) = quick_json("blocks-n", "experiments-quick");
    assert_eq!(rows.len(), 1, "{stdout}");
    let row = &rows[0];
    assert_eq!(row["family"], "blocks");
    assert_eq!(row["varied"], "number of blocks n");
    assert_eq!(row["omega_paper"], 0.8);
    let quick_cases = experiments::rows(experiments::Mode::Quick)
        .iter()
        .find(|r| r.id == "blocks-n")
        .map_or(0, |r| r.cases.len());
    assert_eq!(row["cases"].as_u64(), Some(quick_cases as u64));
    for key in ["munav_success", "bug2_success"] {
        let v = row[key].as_f64();
        assert!(v.is_some_and(|v| (0.0..=1.0).contains(&v)), "{key}: {row}");
    }
    // Blocks are easy: everything reaches the goal, so Ω exists.
    let omega = row["omega"].as_f64();
    assert!(omega.is_some_and(|o| o > 0.0 && o < 5.0), "{row}");
    // The files are written too, and the figure is well-formed.
    let md = std::fs::read_to_string(out.join("RESULTS.md")).unwrap_or_default();
    assert!(md.contains("| blocks | number of blocks n |"), "{md}");
    let svg = std::fs::read_to_string(out.join("figures").join("blocks-n.svg")).unwrap_or_default();
    let doc = parse_svg(&svg);
    assert_eq!(count(&doc, "polyline"), 3);
}

#[test]
fn bad_arguments_exit_with_status_2() {
    for args in [
        &["experiments", "--family", "nope"][..],
        &["experiments", "--bogus"][..],
        &["experiments", "--out"][..],
        // The success benchmark's selection with another family would be
        // ignored: refused instead.
        &[
            "experiments",
            "--quick",
            "--family",
            "blocks-n",
            "--seed",
            "3",
        ][..],
        &[
            "experiments",
            "--quick",
            "--family",
            "noise",
            "--noise-level",
            "1",
        ][..],
        &[
            "experiments",
            "--quick",
            "--family",
            "spirals",
            "--algorithm",
            "apf",
        ][..],
    ] {
        let o = munav_bin(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    }
    // An algorithm named twice (in one list or two flags), as `scen --algo`
    // refuses it: it was accepted, ran once and was named twice in
    // RESULTS.md's command line.
    for args in [
        &[
            "experiments",
            "--quick",
            "--family",
            "success",
            "--algorithm",
            "munav,munav",
        ][..],
        &[
            "experiments",
            "--quick",
            "--algorithm",
            "apf",
            "--algorithm",
            "bug1,apf",
        ][..],
    ] {
        let o = munav_bin(args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert!(
            stderr.ends_with(" is given twice\n") && stderr.lines().count() == 1,
            "{stderr}"
        );
        assert!(!stderr.contains("runs in"), "ran before refusing: {stderr}");
    }
}

/// An output folder that cannot be made is refused before any run, on one
/// line (before, the rows ran first and their work was lost).
#[test]
fn an_unusable_output_folder_is_refused_before_running() {
    let (file, out) = scratch_out("experiments-out-is-a-file");
    std::fs::write(&file, "not a folder").unwrap_or_else(|e| panic!("{e}"));
    let o = munav_bin(&[
        "experiments",
        "--quick",
        "--family",
        "blocks-n",
        "--out",
        &out,
    ]);
    assert_eq!(o.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert_eq!(stderr.trim().lines().count(), 1, "{stderr}");
    // Named by its option (it said `cannot create …: Not a directory`).
    assert!(stderr.contains("--out: cannot create"), "{stderr}");
    assert!(!stderr.contains("rows in"), "ran before refusing: {stderr}");
}

#[test]
fn quick_success_benchmark_json_has_every_class_and_algorithm() {
    let (out, rows, stdout) = quick_json("success", "experiments-success");
    let algorithms: Vec<&str> = experiments::success::ALGORITHMS
        .iter()
        .map(|a| a.name())
        .collect();
    for name in [
        "munav",
        "munav-paper",
        "bug2-left",
        "bug2-right",
        "apf",
        "bug1",
    ] {
        assert!(algorithms.contains(&name), "{name} is benchmarked");
    }
    let worlds = experiments::success::worlds(experiments::Mode::Quick);
    let mut classes: Vec<&str> = worlds.iter().map(|w| w.class).collect();
    classes.sort_unstable();
    classes.dedup();
    let levels = experiments::success::noise_levels(experiments::Mode::Quick).len();
    // Noise-free: every class and `all`; noisy levels: `all` only.
    assert_eq!(
        rows.len(),
        algorithms.len() * (classes.len() + 1 + (levels - 1)),
        "{stdout}"
    );
    for row in &rows {
        assert_eq!(row["kind"], "success", "{row}");
        assert!(algorithms.contains(&row["algorithm"].as_str().unwrap_or("")));
        for key in [
            "worlds",
            "runs",
            "reached",
            "contacts",
            "runs_with_contacts",
        ] {
            assert!(row[key].is_u64(), "{key}: {row}");
        }
        for key in ["bearing_deg", "range", "dropout"] {
            assert!(row["noise"][key].is_f64(), "{key}: {row}");
        }
        let s = row["success"].as_f64().unwrap_or(-1.0);
        assert!((0.0..=1.0).contains(&s), "{row}");
        if row["reached"].as_u64() > Some(0) {
            let (m, p) = (row["median_ratio"].as_f64(), row["p95_ratio"].as_f64());
            assert!(m.is_some_and(|m| m > 0.9) && p >= m, "{row}");
        }
    }
    // Every run on an empty arena is the straight line: ratio ≈ 1.
    let empty: Vec<&serde_json::Value> = rows.iter().filter(|r| r["class"] == "empty").collect();
    assert_eq!(empty.len(), algorithms.len());
    for r in empty {
        assert_eq!(r["success"], 1.0, "{r}");
        assert!(
            r["p95_ratio"].as_f64().is_some_and(|p| p <= 1.0 + 1e-9),
            "{r}"
        );
    }
    let md = std::fs::read_to_string(out.join("RESULTS.md")).unwrap_or_default();
    assert!(md.contains("## Success beyond the paper"), "{md}");
    // The mapping planner's yardstick: on the empty arenas, the grid's
    // shortest path exactly.
    assert!(md.contains("### What a map buys"), "{md}");
    assert!(md.contains("| empty | 2 | 1.00 / 1.00 |"), "{md}");
    for file in ["success-ratio.svg", "success-noise.svg"] {
        let svg = std::fs::read_to_string(out.join("figures").join(file)).unwrap_or_default();
        let doc = parse_svg(&svg);
        assert_eq!(series_lines(&doc), algorithms.len(), "{file}");
    }
}

/// RESULTS.md's first line names the command that makes it again, with the
/// options that chose the runs (it said `munav experiments --quick
/// --family success` of a run with `--seed 3`, whose worlds are not the
/// published ones), and counts every run its sections report (it said
/// "0 runs" of the success benchmark's).
#[test]
fn results_header_names_the_command_and_counts_every_run() {
    let (out, dir) = scratch_out("experiments-header");
    let o = munav_bin(&[
        "experiments",
        "--quick",
        "--family",
        "success",
        "--algorithm",
        "munav,bug2-left",
        "--noise-level",
        "0",
        "--seed",
        "3",
        "--out",
        &dir,
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let md = std::fs::read_to_string(out.join("RESULTS.md")).unwrap_or_default();
    let header = md.lines().nth(2).unwrap_or_default();
    assert!(
        header.starts_with(
            "*Generated by `munav experiments --quick --family success --algorithm munav,bug2-left --noise-level 0 --seed 3`;"
        ),
        "{header}"
    );
    // The success section's own count: "… N runs in S s."
    let words = md.split_whitespace().collect::<Vec<_>>();
    let section = words
        .windows(3)
        .find(|w| w[1] == "runs" && w[2] == "in")
        .map(|w| w[0])
        .unwrap_or_else(|| panic!("the success section counts its runs: {md}"));
    let worlds = experiments::success::worlds(experiments::Mode::Quick).len();
    assert_eq!(
        section,
        (2 * worlds).to_string(),
        "two algorithms, one level"
    );
    assert!(
        header.contains(&format!(" {section} runs, ")),
        "the header counts the benchmark's {section} runs: {header}"
    );
}

/// `--family robustness` runs neither the table's rows nor the noise
/// study, and says nothing of them: its notes said `0 rows` and `noise
/// study done`, and its summary began with the rows' empty table header.
#[test]
fn a_family_says_only_what_it_ran() {
    let (_, dir) = scratch_out("experiments-robustness");
    let o = munav_bin(&[
        "experiments",
        "--quick",
        "--family",
        "robustness",
        "--out",
        &dir,
    ]);
    let (stdout, stderr) = (
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr),
    );
    assert!(o.status.success(), "{stderr}");
    assert!(stderr.contains("robustness study"), "{stderr}");
    for stage in ["rows in", "noise study"] {
        assert!(!stderr.contains(stage), "{stage:?} in:\n{stderr}");
    }
    assert!(!stdout.contains("paper  cases"), "{stdout}");
    assert!(stdout.contains("wrote "), "{stdout}");
}
