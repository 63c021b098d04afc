//! `munav run FILE|- --algo ALGO [--max-steps N] [--json]`.

use std::path::{Path, PathBuf};

use clap::Args;
use clap::builder::PossibleValuesParser;
use munav::scenario::import::Kind;

use super::import::Sniffed;
use munav::sim::{Outcome, Simulation};
use munav::{Algorithm, Scenario};

use super::{Refused, emit, is_stdin};

/// `munav run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The scenario file (JSON), or `-` for standard input.
    #[arg(value_name = "FILE|-")]
    file: PathBuf,
    /// The algorithm.
    #[arg(long, value_name = "ALGO", value_parser = algorithm_names())]
    algo: String,
    /// Overrides the scenario's `max_steps`.
    #[arg(long, value_name = "N", allow_negative_numbers = true, value_parser = super::step_budget)]
    max_steps: Option<u64>,
    /// Print the outcome as one JSON object, with `shortest_length`: the
    /// length (m) of the shortest path found for the robot's disc from
    /// start to goal (`munav::analysis::shortest`), `null` where none is
    /// found; in the world as written at t = 0 (motions, events and a moved
    /// goal are not taken into account).
    #[arg(long)]
    json: bool,
    /// Write the run to this CSV file: one row per step (`step`, `time`
    /// s, `x`, `y` m world frame, `heading` rad, then every telemetry
    /// channel of the algorithm, by name; a cell is empty at step 0 and
    /// where a channel is not a finite number). A trace that may pass 1 GB
    /// is announced on standard error once its first 16,384 steps are
    /// written.
    #[arg(long, value_name = "FILE.csv")]
    trace: Option<PathBuf>,
}

/// The algorithms' stable names, for `--algo` (with suggestions on typos).
pub fn algorithm_names() -> PossibleValuesParser {
    PossibleValuesParser::new(Algorithm::ALL.map(Algorithm::name))
}

/// Parses a name `algorithm_names` accepted.
pub fn algorithm(name: &str) -> Result<Algorithm, Refused> {
    Algorithm::from_name(name)
        .ok_or_else(|| munav::ScenarioError::UnknownAlgorithm(name.to_owned()).into())
}

/// Refuses an algorithm named twice in the list of option `flag`
/// (`--algo: munav is given twice`): `scen --algo` ran every problem twice
/// and printed each row twice, `experiments --algorithm` ran it once but
/// wrote the list as given into RESULTS.md's command line.
pub fn refuse_repeated(flag: &str, algos: &[Algorithm]) -> Result<(), Refused> {
    for (k, a) in algos.iter().enumerate() {
        if algos[..k].contains(a) {
            return Err(Refused(format!("{flag}: {} is given twice", a.name())));
        }
    }
    Ok(())
}

/// Reads and validates a scenario from a file, or standard input for `-`.
pub fn read_scenario(path: &Path) -> Result<Scenario, Refused> {
    read_scenario_with_max_steps(path, None)
}

/// [`read_scenario`], its `max_steps` replaced by `max_steps` (when given)
/// before validation.
fn read_scenario_with_max_steps(path: &Path, max_steps: Option<u64>) -> Result<Scenario, Refused> {
    let stdin = is_stdin(path);
    let source = if stdin {
        "standard input".to_owned()
    } else {
        format!("{:?}", path.display().to_string())
    };
    let bytes = super::read_capped(path, true, munav::scenario::limits::MAX_JSON_BYTES, &source)?;
    scenario_of_bytes(path, bytes, max_steps)
}

/// The scenario of the file `path`'s `bytes` (standard input's for `-`),
/// its `max_steps` replaced by `max_steps` (when given) before validation.
pub(crate) fn scenario_of_bytes(
    path: &Path,
    bytes: Vec<u8>,
    max_steps: Option<u64>,
) -> Result<Scenario, Refused> {
    let stdin = is_stdin(path);
    let source = if stdin {
        "standard input".to_owned()
    } else {
        format!("{:?}", path.display().to_string())
    };
    let not_a_scenario = |bytes: &[u8]| {
        let file = if stdin { "FILE" } else { &source };
        not_a_scenario(path, bytes, file).map(|what| Refused(format!("{source}: {what}")))
    };
    let text = String::from_utf8(bytes).map_err(|e| {
        not_a_scenario(e.as_bytes()).unwrap_or_else(|| {
            Refused(format!(
                "{source}: {}",
                munav::error::not_utf8(e.as_bytes(), &e.utf8_error())
            ))
        })
    })?;
    Scenario::from_json_with_max_steps(&text, max_steps).map_err(|e| {
        if let munav::ScenarioError::Malformed(_) = e {
            if let Some(refusal) = not_a_scenario(text.as_bytes()) {
                return refusal;
            }
        }
        // A budget from the command line is named as the user gave it, a
        // number of the file as the file writes it.
        let message = e.to_string();
        match message.strip_prefix("max_steps: ") {
            Some(rest) if max_steps.is_some() => Refused(format!("{source}: --max-steps: {rest}")),
            _ => Refused(format!(
                "{source}: {}",
                super::literal::as_written(&text, &message)
            )),
        }
    })
}

/// What a file given as a scenario is when it is one of the map files
/// the importers read (by its first bytes, [`super::import::sniff`]), and
/// the command that reads it (`file` as the user named it); `None` for
/// anything else. Asked only of a file that is not a scenario.
fn not_a_scenario(path: &Path, bytes: &[u8], file: &str) -> Option<String> {
    let (kind, what) = match super::import::sniff(bytes)? {
        Sniffed::Map(kind, what) => (kind, what),
        Sniffed::Scen => {
            return Some(format!(
                "a MovingAI .scen file of problems on a map, not a scenario (JSON): `munav scen MAP {file}` runs them, `munav import MAP --scen {file} --index K` makes a scenario of one"
            ));
        }
    };
    // `--kind` only where the name says another kind (or `.scen`): a name
    // that says none is read by its content, as here.
    let name = path.to_string_lossy().to_ascii_lowercase();
    let named = Kind::from_file_name(&name);
    let option = if named.is_some_and(|k| k != kind) || name.ends_with(".scen") {
        format!(" --kind {}", kind.name())
    } else {
        String::new()
    };
    Some(format!(
        "{what}, not a scenario (JSON): `munav import{option} {file}` makes a scenario on it"
    ))
}

/// Runs the scenario and prints its outcome; exit 0 whatever the outcome.
pub fn run(args: RunArgs) -> Result<(), Refused> {
    let algo = algorithm(&args.algo)?;
    let scenario = read_scenario_with_max_steps(&args.file, args.max_steps)?;
    let mut sim = Simulation::new(&scenario, algo)?;
    sim.set_recording(false);
    // A run may take long (10⁷ steps, a heavy world): a bar on a terminal.
    let bar = super::progress::bar(scenario.max_steps, "steps", args.json);
    let outcome = match &args.trace {
        Some(path) => {
            refuse_trace_over_input(path, &args.file)?;
            run_traced(&mut sim, scenario.max_steps, scenario.dt, path, &bar)
        }
        None => {
            while sim.status() == munav::Status::Running {
                sim.run(PROGRESS_STEPS);
                bar.set_position(sim.outcome().steps);
            }
            Ok(Some(sim.outcome()))
        }
    };
    bar.finish_and_clear();
    let Some(outcome) = outcome? else {
        // The trace's reader closed its pipe (`--trace /dev/stdout | head`):
        // the run ends there, quietly, as a closed standard output ends
        // `emit`'s lines. No outcome: the run was cut short.
        return Ok(());
    };
    let shortest = munav::analysis::shortest::for_scenario(&scenario).map(|p| p.length);
    if args.json {
        let mut value = serde_json::to_value(outcome)?;
        if let Some(map) = value.as_object_mut() {
            map.insert("shortest_length".to_owned(), serde_json::json!(shortest));
        }
        emit(&serde_json::to_string(&value)?)
    } else {
        print_outcome(algo, &outcome, shortest)
    }
}

/// Steps between two updates of `munav run`'s progress bar.
const PROGRESS_STEPS: u64 = 16_384;

/// Refuses a `--trace` that names the scenario file itself (`munav run
/// s.json --trace s.json`), which the CSV would replace, also when the
/// scenario came from standard input (`munav run - --trace s.json <
/// s.json` replaced it), and `--trace -`, which wrote a file named `-`
/// where standard output was meant.
fn refuse_trace_over_input(trace: &Path, input: &Path) -> Result<(), Refused> {
    let named = format!("--trace {:?}", trace.display().to_string());
    if is_stdin(trace) {
        return Err(Refused(format!(
            "{named}: standard output carries the outcome; give the trace a file (/dev/stdout writes both there)"
        )));
    }
    let same = if is_stdin(input) {
        stdin_is(trace)
    } else {
        same_file(trace, input)
    };
    if same {
        let what = if is_stdin(input) {
            "is the file standard input was read from"
        } else {
            "is the scenario file itself"
        };
        return Err(Refused(format!(
            "{named}: {what}; the trace would replace it"
        )));
    }
    Ok(())
}

/// Whether `a` and `b` name the same file: the same file system and
/// inode, so also through a hard link (`--trace` writes a file with other
/// names in place: `munav run s.json --trace hard-link-of-s.json` replaced
/// the scenario with its trace) or a symbolic one.
#[cfg(unix)]
fn same_file(a: &Path, b: &Path) -> bool {
    use std::os::unix::fs::MetadataExt;
    match (std::fs::metadata(a), std::fs::metadata(b)) {
        (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
        _ => false,
    }
}

/// Whether `a` and `b` name the same file, by their canonical paths.
#[cfg(not(unix))]
fn same_file(a: &Path, b: &Path) -> bool {
    match (std::fs::canonicalize(a), std::fs::canonicalize(b)) {
        (Ok(a), Ok(b)) => a == b,
        _ => false,
    }
}

/// Whether standard input is the regular file at `path` (the same file
/// system and inode).
#[cfg(unix)]
fn stdin_is(path: &Path) -> bool {
    use std::os::fd::AsFd;
    use std::os::unix::fs::MetadataExt;
    let Ok(fd) = std::io::stdin().as_fd().try_clone_to_owned() else {
        return false;
    };
    let (Ok(ours), Ok(theirs)) = (std::fs::File::from(fd).metadata(), std::fs::metadata(path))
    else {
        return false;
    };
    ours.is_file() && ours.dev() == theirs.dev() && ours.ino() == theirs.ino()
}

/// Whether standard input is the file at `path`: not known here.
#[cfg(not(unix))]
fn stdin_is(_: &Path) -> bool {
    false
}

/// Runs like [`Simulation::run`], writing every step's state to a CSV file.
/// A trace to a regular file (new or existing) goes to a temporary file
/// beside it, renamed over it once every row is written: a run that fails
/// (a full disk) leaves the file already there as it was, and no partial
/// trace. A device or pipe (`/dev/stdout`) is written directly; `None`
/// when its reader closed it, which ends the run (it said `--trace
/// "/dev/stdout": Broken pipe`, exit 2).
fn run_traced(
    sim: &mut Simulation,
    max_steps: u64,
    dt: f64,
    path: &Path,
    bar: &indicatif::ProgressBar,
) -> Result<Option<Outcome>, Refused> {
    let at = |e: std::io::Error| {
        Refused(format!(
            "--trace {:?}: {}",
            path.display().to_string(),
            munav::error::Io(&e)
        ))
    };
    match std::fs::metadata(path) {
        Ok(m) if m.is_dir() => {
            return Err(at(std::io::Error::from(std::io::ErrorKind::IsADirectory)));
        }
        Ok(m) if !m.is_file() => {
            let file = std::fs::OpenOptions::new()
                .write(true)
                .open(path)
                .map_err(at)?;
            return match write_trace(sim, max_steps, dt, file, bar) {
                Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(None),
                other => other.map(Some).map_err(at),
            };
        }
        _ => {}
    }
    munav::analysis::replace_file(path, |file| write_trace(sim, max_steps, dt, file, bar))
        .map(Some)
        .map_err(at)
}

/// [`run_traced`]'s rows, written to `file`.
fn write_trace(
    sim: &mut Simulation,
    max_steps: u64,
    dt: f64,
    file: std::fs::File,
    bar: &indicatif::ProgressBar,
) -> std::io::Result<Outcome> {
    use std::io::Write;
    let mut out = std::io::BufWriter::new(file);
    let mut header = String::from("step,time,x,y,heading");
    for name in sim.channels() {
        header.push(',');
        header.push_str(name);
    }
    writeln!(out, "{header}")?;
    let row = |sim: &Simulation, step: u64, out: &mut std::io::BufWriter<std::fs::File>| {
        let p = sim.position();
        let mut line = format!(
            "{step},{:?},{:?},{:?},{:?}",
            step as f64 * dt,
            p.x,
            p.y,
            sim.heading()
        );
        for v in sim.telemetry() {
            line.push(',');
            if v.is_finite() {
                // Debug: shortest round-trip form, exponent for tiny or huge values.
                line.push_str(&format!("{v:?}"));
            }
        }
        writeln!(out, "{line}")?;
        // u64: a 32-bit usize would overflow past 4 GB.
        Ok::<_, std::io::Error>(line.len() as u64 + 1)
    };
    let mut written = row(sim, 0, &mut out)?;
    let mut told = false;
    let mut step = 0;
    while step < max_steps && sim.status() == munav::Status::Running {
        sim.step();
        step += 1;
        written += row(sim, step, &mut out)?;
        if step % PROGRESS_STEPS == 0 {
            bar.set_position(step);
            if !told && sim.status() == munav::Status::Running {
                told = true;
                if let Some(line) = large_trace(written as f64 / (step + 1) as f64, max_steps) {
                    use munav::analysis::experiments::Progress as _;
                    super::progress::Bar(bar.clone()).note(&line);
                }
            }
        }
    }
    out.flush()?;
    Ok(sim.outcome())
}

/// Bytes of a trace above which `munav run --trace` says how large it may
/// grow (1 GB).
const LARGE_TRACE: f64 = 1e9;

/// The line `munav run --trace` prints on standard error, once, after
/// the first [`PROGRESS_STEPS`] steps of a run still going, when their
/// rows' mean length (`row` bytes) for every step of the budget
/// (`max_steps`) would pass [`LARGE_TRACE`]: a 10⁷-step run wrote 1.2 GB
/// in 2 s without a word.
fn large_trace(row: f64, max_steps: u64) -> Option<String> {
    let bytes = row * (max_steps + 1) as f64;
    (bytes >= LARGE_TRACE).then(|| {
        format!(
            "munav: --trace: about {:.1} GB if the run takes its budget of {max_steps} steps ({row:.0} bytes a row so far); --max-steps bounds it",
            bytes / 1e9
        )
    })
}

fn print_outcome(algo: Algorithm, o: &Outcome, shortest: Option<f64>) -> Result<(), Refused> {
    let shortest = match shortest {
        Some(l) => format!(", shortest path {l:.3} m"),
        None => String::new(),
    };
    // Contacts by moving obstacles exist only in dynamic worlds.
    let caused = if o.obstacle_contacts > 0 {
        format!(
            " (robot-caused; {} by moving obstacles)",
            o.obstacle_contacts
        )
    } else {
        String::new()
    };
    // Infinite in a world without obstacles or arena (`--json` writes
    // null): it said `min clearance inf m`.
    let clearance = if o.min_clearance.is_finite() {
        format!("min clearance {:.3} m", o.min_clearance)
    } else {
        "no obstacle".to_owned()
    };
    emit(&format!(
        "{}: {} after {} steps ({:.2} s simulated), path {:.3} m, {} contacts{caused}, {clearance}{shortest}",
        algo.name(),
        o.status,
        o.steps,
        o.time,
        o.path_length,
        o.contacts,
    ))
}
