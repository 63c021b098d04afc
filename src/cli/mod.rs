//! The command line: one [`Command`] variant and one module per subcommand.
//!
//! To add a subcommand: a variant in [`Command`] whose payload is the
//! subcommand's `#[derive(Args)]` struct, one arm in [`Command::execute`],
//! and a module here with that struct and its `run` function returning
//! `Result<(), Refused>`.

use std::ffi::OsString;
use std::io::Write as _;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod bench;
mod completions;
mod experiments;
mod import;
mod literal;
mod presets;
mod progress;
mod run;
mod scen;
// The library's test generator, which the binary's tests cannot reach.
#[cfg(test)]
#[path = "../xorshift.rs"]
mod xorshift;

/// µNav robot navigation (Mastrogiovanni, Sgorbissa, Zaccaria 2009) with
/// the bug family and APF as baselines: scenarios, runs, benchmarks and the
/// paper's experiments.
///
/// Exit status: 0 when the command ran (for `run`, whatever the outcome),
/// 2 with a one-line message on stderr for bad input.
#[derive(Debug, Parser)]
#[command(name = "munav", version, propagate_version = true)]
pub struct Cli {
    /// The subcommand; `None` is refused with a hint.
    #[command(subcommand)]
    command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
enum Command {
    /// List the scenario generators with their parameters' defaults;
    /// `munav presets NAME` describes one.
    Presets(presets::PresetsArgs),
    /// Print a generated scenario (the JSON format).
    Preset(presets::PresetArgs),
    /// Run one scenario and print its outcome.
    Run(run::RunArgs),
    /// Measure steps/s per algorithm and family, and closest-obstacle queries/s.
    Bench(bench::BenchArgs),
    /// Run the paper's experiments; write RESULTS.md and figures.
    Experiments(experiments::ExperimentsArgs),
    /// Print a shell completion script (e.g. `munav completions bash`).
    Completions(completions::CompletionsArgs),
    /// Import an occupancy map (MovingAI .map, ROS .yaml, .pgm/.png) and print a scenario on it.
    Import(import::ImportArgs),
    /// Check a scenario or a map file: `ok` (exit 0) or the first problem (exit 2).
    Validate(import::ValidateArgs),
    /// Run the problems of a MovingAI .scen file; success rate and path ÷ optimal per bucket.
    Scen(scen::ScenArgs),
}

impl Command {
    fn execute(self) -> Result<(), Refused> {
        match self {
            Command::Presets(a) => presets::list(a),
            Command::Preset(a) => presets::preset(a),
            Command::Run(a) => run::run(a),
            Command::Bench(a) => bench::bench(a),
            Command::Experiments(a) => experiments::experiments(a),
            Command::Completions(a) => completions::completions(a),
            Command::Import(a) => import::run(a),
            Command::Validate(a) => import::validate(a),
            Command::Scen(a) => scen::run(a),
        }
    }
}

/// A number option's value (`--cell 0.05`), or what it must be: Rust's
/// own messages (`invalid float literal`, `invalid digit found in string`)
/// are not the command line's words. NaN and ∞ parse; the option's own
/// check names them.
pub(crate) fn number(text: &str) -> Result<f64, String> {
    text.trim()
        .parse()
        .map_err(|_| format!("must be a number (got {text:?})"))
}

/// A whole-number option's value (`--max-steps 5000`, `--index 3`), or
/// what it must be: `1e3` and `5000.0` are taken when whole, as the
/// scenario format takes them.
pub(crate) fn whole(text: &str) -> Result<u64, String> {
    whole_at_least(text, 0)
}

/// [`whole`], at least `min` (the messages name `min`). Wholeness is
/// judged by the digits, not the f64 read from them (`1e-400` reads as 0,
/// `0.99999999999999999999` as 1: `--index 1e-400` took problem 0).
fn whole_at_least(text: &str, min: u64) -> Result<u64, String> {
    let t = text.trim();
    let digits_whole = presets::decimal_is_whole(t) != Some(false);
    let n = match t.parse::<u64>() {
        Ok(n) => Some(n),
        Err(_) => match t.parse::<f64>() {
            Ok(x)
                if digits_whole
                    && x.fract() == 0.0
                    && (0.0..=9_007_199_254_740_991.0).contains(&x) =>
            {
                Some(x as u64)
            }
            Ok(x) if digits_whole && x.fract() == 0.0 && x > 0.0 => {
                return Err(format!(
                    "must be a whole number from {min} to 9007199254740991 (got {text:?})"
                ));
            }
            _ => None,
        },
    };
    match n {
        Some(n) if n >= min => Ok(n),
        _ => Err(format!("must be a whole number ≥ {min} (got {text:?})")),
    }
}

/// [`whole`] as an index (`usize`).
pub(crate) fn index(text: &str) -> Result<usize, String> {
    whole(text).and_then(|n| {
        usize::try_from(n).map_err(|_| format!("must be a whole number ≥ 0 (got {text:?})"))
    })
}

/// A step budget (`run --max-steps`, `scen --max-steps`): a whole number
/// in the format's range [1, `MAX_STEPS`], named in every refusal (`1e20`
/// was refused as past 2^53, then `2e7` as past 10,000,000: two ranges for
/// one option).
pub(crate) fn step_budget(text: &str) -> Result<u64, String> {
    let max = munav::scenario::limits::MAX_STEPS;
    match whole_at_least(text, 1) {
        Ok(n) if n <= max => Ok(n),
        _ => Err(format!(
            "must be a whole number in [1, {max}] (got {text:?})"
        )),
    }
}

/// [`whole`], at least 1.
pub(crate) fn positive_whole(text: &str) -> Result<u64, String> {
    whole_at_least(text, 1)
}

/// A refused command line or input: printed on one line, exit status 2.
pub struct Refused(pub String);

impl<E: std::fmt::Display> From<E> for Refused {
    fn from(e: E) -> Self {
        Refused(e.to_string())
    }
}

/// Parses `std::env::args_os()` and runs the command.
pub fn main() -> ExitCode {
    remove_temporary_files_on_signal();
    let result = parse(std::env::args_os()).and_then(|cli| match cli.command {
        Some(command) => command.execute(),
        None => Err(Refused(
            "missing command (presets, preset, run, bench, experiments, import, validate, scen or completions; see `munav --help`)"
                .into(),
        )),
    });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Refused(msg)) => {
            // Not `eprintln!`, which panics (exit 101) when stderr cannot
            // be written (`2>/dev/full`): the status says it anyway.
            let _ = writeln!(std::io::stderr(), "munav: {}", one_line(&msg));
            ExitCode::from(2)
        }
    }
}

/// On SIGINT, SIGTERM or SIGHUP (Ctrl-C, `kill`, a closed terminal),
/// removes the temporary files being written
/// ([`munav::analysis::remove_temporary_files`]: `munav run --trace`'s
/// `.t.csv.munav-PID.tmp` was left behind, as large as the trace so far),
/// then ends the process by the signal's default action, as before (a
/// shell sees it killed by SIGINT). From a thread of its own, so nothing
/// runs in the signal handler itself. A signal ignored on entry stays
/// ignored (`nohup munav experiments &` ignores SIGHUP, a background job
/// of a script SIGINT), so only where the ignored ones are known (Linux's
/// `/proc`); elsewhere, and when the handler cannot be set up, the signals
/// act as before.
#[cfg(unix)]
fn remove_temporary_files_on_signal() {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let Some(ignored) = ignored_signals() else {
        return;
    };
    let caught: Vec<i32> = [SIGINT, SIGTERM, SIGHUP]
        .into_iter()
        .filter(|&s| (1..=64).contains(&s) && ignored & (1 << (s - 1)) == 0)
        .collect();
    if caught.is_empty() {
        return;
    }
    let Ok(mut signals) = signal_hook::iterator::Signals::new(caught) else {
        return;
    };
    let spawned = std::thread::Builder::new()
        .name("signals".into())
        .spawn(move || {
            if let Some(signal) = signals.forever().next() {
                munav::analysis::remove_temporary_files();
                let _ = signal_hook::low_level::emulate_default_handler(signal);
                // The default action of these three ends the process.
                std::process::exit(128 + signal);
            }
        });
    drop(spawned);
}

/// The signals this process ignores (bit n − 1 for signal n), from
/// `/proc/self/status`'s `SigIgn` mask; `None` where that is not known.
#[cfg(unix)]
fn ignored_signals() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let mask = status.lines().find_map(|l| l.strip_prefix("SigIgn:"))?;
    u64::from_str_radix(mask.trim(), 16).ok()
}

/// No signals to handle here.
#[cfg(not(unix))]
fn remove_temporary_files_on_signal() {}

/// Parses a command line. `--help` and `--version` are printed here and
/// return a `Cli` without a command's work to do... they exit instead.
fn parse<I: IntoIterator<Item = OsString>>(args: I) -> Result<Cli, Refused> {
    match Cli::try_parse_from(join_negative_values(args)) {
        Ok(cli) => Ok(cli),
        Err(e) if !e.use_stderr() => {
            // --help, --version, `help`: print on stdout and stop, with
            // status 2 when stdout cannot take it (`--help >/dev/full`
            // exited 0), as every command's output; a closed pipe
            // (`munav --help | head -1`) is not an error.
            // (clap's own print: styled on a terminal only.)
            stdout_written(e.print().and_then(|()| std::io::stdout().flush()))?;
            std::process::exit(0);
        }
        Err(e) => Err(Refused(clap_message(&e))),
    }
}

/// Parses a command line without running it or printing anything:
/// `Ok` when it parses (or asks for help or the version), else the
/// one-line message `main` would print. For the fuzz target and the
/// property test.
#[cfg_attr(
    not(any(test, fuzzing)),
    expect(dead_code, reason = "used by the property test and fuzz/")
)]
pub fn check_args<I: IntoIterator<Item = OsString>>(args: I) -> Result<(), String> {
    match Cli::try_parse_from(join_negative_values(args)) {
        Ok(_) => Ok(()),
        Err(e) if !e.use_stderr() => Ok(()),
        Err(e) => Err(one_line(&clap_message(&e))),
    }
}

/// The options whose value may be negative without being a number clap
/// knows (`--start -1,2`, a cell its parser refuses with its own message;
/// `--buckets -1` or `-3-5`, a list, said `unexpected argument '-1' found
/// (tip: to pass '-1' as a value, use '-- -1')`).
const NEGATIVE_VALUE_OPTIONS: [&str; 3] = ["--start", "--goal", "--buckets"];

/// `args` with `--start -1,2` written `--start=-1,2`: clap takes a word
/// starting with `-` for an option, so it said `unexpected argument '-1'
/// found`. Only a next word of `-` then a digit or `.` is joined; letting
/// the option take any word starting with `-` (`allow_hyphen_values`) made
/// `--start --goal 1,2` take `--goal` as the start, and clap then said
/// `unexpected argument '1,2' found` instead of naming the missing value.
/// Nothing after `--` is joined.
fn join_negative_values<I: IntoIterator<Item = OsString>>(args: I) -> Vec<OsString> {
    let mut out: Vec<OsString> = Vec::new();
    let mut escaped = false;
    for arg in args {
        let negative = arg
            .to_str()
            .and_then(|a| a.strip_prefix('-'))
            .is_some_and(|rest| rest.starts_with(|c: char| c.is_ascii_digit() || c == '.'));
        if let Some(last) = out.last_mut() {
            let joins = !escaped
                && negative
                && last
                    .to_str()
                    .is_some_and(|l| NEGATIVE_VALUE_OPTIONS.contains(&l));
            if joins {
                last.push("=");
                last.push(&arg);
                continue;
            }
        }
        escaped |= arg == "--";
        out.push(arg);
    }
    out
}

/// clap's multi-line error ("error: ...", an indented list, a tip, the
/// usage, "For more information...") as one line: the message and its
/// details and tips, without the usage (`--help` shows that).
fn clap_message(e: &clap::Error) -> String {
    let text = e.render().to_string();
    let mut parts: Vec<String> = Vec::new();
    for line in text.lines() {
        let line = line.trim();
        if line.starts_with("Usage:") || line.starts_with("For more information") {
            break;
        }
        if line.is_empty() {
            continue;
        }
        let line = line.strip_prefix("error: ").unwrap_or(line);
        if line.starts_with("tip:") {
            parts.push(format!("({line})"));
        } else {
            parts.push(line.to_owned());
        }
    }
    parts.join(" ")
}

/// Longest message printed (characters), cut with `…`: a message quoting a
/// command-line value or a file name quotes it whole (an argument of
/// 100 000 characters made a line of 100 kB).
const MAX_MESSAGE_CHARS: usize = 1000;

/// `text` with every control character escaped (as in a JSON string), so a
/// message quoting user input stays on one line, and cut at
/// [`MAX_MESSAGE_CHARS`].
fn one_line(text: &str) -> String {
    let mut out = String::with_capacity(text.len().min(4 * MAX_MESSAGE_CHARS));
    for (k, c) in text.chars().enumerate() {
        if k == MAX_MESSAGE_CHARS {
            out.push('…');
            break;
        }
        match c {
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\t' => out.push_str("\\t"),
            c if c.is_control() => out.push_str(&format!("\\u{{{:04x}}}", u32::from(c))),
            c => out.push(c),
        }
    }
    out
}

/// Whether `path` names standard input (`-`), as the file arguments of
/// `run`, `validate`, `import` and `scen` may.
pub fn is_stdin(path: &std::path::Path) -> bool {
    path.as_os_str() == "-"
}

/// The bytes of the file at `path`, or of standard input where `path` is
/// `-` and `stdin` is set, at most `limit` bytes: a longer input
/// (`/dev/zero`, a mistaken multi-gigabyte file) is refused after reading
/// `limit + 1` bytes instead of filling the memory. `source` names the
/// input in messages.
pub fn read_capped(
    path: &std::path::Path,
    stdin: bool,
    limit: usize,
    source: &str,
) -> Result<Vec<u8>, Refused> {
    let at = |e: std::io::Error| Refused(format!("{source}: {}", munav::error::Io(&e)));
    let too_large = || too_large(source, limit);
    let bytes = if stdin && is_stdin(path) {
        read_at_most(std::io::stdin().lock(), limit).map_err(at)?
    } else {
        let file = std::fs::File::open(path).map_err(at)?;
        // A regular file says how long it is: refuse before reading.
        let meta = file.metadata().map_err(at)?;
        if meta.is_file() && meta.len() > u64::try_from(limit).unwrap_or(u64::MAX) {
            return Err(too_large());
        }
        read_at_most(file, limit).map_err(at)?
    };
    if bytes.len() > limit {
        return Err(too_large());
    }
    Ok(bytes)
}

/// The refusal of an input (`source`) longer than `limit` bytes.
pub fn too_large(source: &str, limit: usize) -> Refused {
    Refused(format!(
        "{source}: larger than the limit of {limit} bytes ({} MiB)",
        limit >> 20
    ))
}

/// The bytes of `r`, at most `limit + 1` of them (one more than `limit`
/// tells a longer input), in a buffer that never holds more than
/// `limit + 1` bytes: it grows by doubling, but not past that.
pub fn read_at_most(mut r: impl std::io::Read, limit: usize) -> std::io::Result<Vec<u8>> {
    const CHUNK: usize = 64 << 10;
    let cap = limit.saturating_add(1);
    let mut bytes: Vec<u8> = Vec::with_capacity(cap.min(CHUNK));
    let mut chunk = vec![0u8; CHUNK.min(cap)];
    while bytes.len() < cap {
        let want = chunk.len().min(cap - bytes.len());
        let n = match r.read(&mut chunk[..want]) {
            Ok(0) => break,
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        };
        if bytes.capacity() - bytes.len() < n {
            let grown = bytes.capacity().saturating_mul(2).max(bytes.len() + n);
            bytes.reserve_exact(grown.min(cap) - bytes.len());
        }
        bytes.extend_from_slice(&chunk[..n]);
    }
    Ok(bytes)
}

/// Prints one line on standard output ([`write_out`]).
pub fn emit(line: &str) -> Result<(), Refused> {
    write_out(&[line.as_bytes(), b"\n"])
}

/// Writes `parts` on standard output, one after the other, and flushes
/// them. A closed pipe (`munav presets | head -1`) ends the output quietly
/// instead of panicking; any other failure (`> /dev/full`) is `standard
/// output: …`. The one way the commands write standard output (`emit`,
/// `completions`).
pub fn write_out(parts: &[&[u8]]) -> Result<(), Refused> {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let written = parts
        .iter()
        .try_for_each(|part| out.write_all(part))
        .and_then(|()| out.flush());
    stdout_written(written)
}

/// What writing standard output came to: a closed pipe (`munav presets |
/// head -1`) is no error, the output ends quietly; any other failure
/// (`> /dev/full`) is `standard output: …`.
fn stdout_written(written: std::io::Result<()>) -> Result<(), Refused> {
    match written {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other.map_err(|e| Refused(format!("standard output: {}", munav::error::Io(&e)))),
    }
}

#[cfg(test)]
mod tests {
    /// Whole-number options name their own lower bound in every refusal.
    #[test]
    fn whole_numbers_name_their_bound() {
        assert_eq!(super::whole("1e3"), Ok(1000));
        assert_eq!(super::positive_whole(" 5.0 "), Ok(5));
        assert_eq!(super::whole("0"), Ok(0));
        for (text, zero, one) in [
            ("-3", "≥ 0", "≥ 1"),
            ("0.5", "≥ 0", "≥ 1"),
            // Fractions that the f64 read from them rounds to a whole
            // number: judged by their digits.
            ("1e-400", "≥ 0", "≥ 1"),
            ("0.99999999999999999999", "≥ 0", "≥ 1"),
            ("3.00000000000000000001", "≥ 0", "≥ 1"),
            ("100000000000000000000.5", "≥ 0", "≥ 1"),
            ("x", "≥ 0", "≥ 1"),
            (
                "1e20",
                "from 0 to 9007199254740991",
                "from 1 to 9007199254740991",
            ),
        ] {
            let at = |bound: &str| format!("must be a whole number {bound} (got {text:?})");
            assert_eq!(super::whole(text), Err(at(zero)));
            assert_eq!(super::positive_whole(text), Err(at(one)));
        }
        assert_eq!(
            super::positive_whole("0"),
            Err("must be a whole number ≥ 1 (got \"0\")".to_owned())
        );
    }

    /// A stream longer than the limit is read to one byte past it, and
    /// the buffer never holds more than that (growing by doubling alone
    /// took up to twice the limit).
    #[test]
    fn a_long_stream_is_read_to_one_byte_past_the_limit() {
        use std::io::Read;
        for limit in [0, 1, 1000, 65_536, 200_001, 3_000_000] {
            let long = std::io::repeat(7).take(u64::try_from(limit).unwrap_or(0) + 1000);
            let got = super::read_at_most(long, limit).unwrap_or_default();
            assert_eq!(got.len(), limit + 1, "limit {limit}");
            assert!(
                got.capacity() <= limit + 1,
                "limit {limit}: {}",
                got.capacity()
            );
            let short = std::io::repeat(7).take(u64::try_from(limit).unwrap_or(0));
            let got = super::read_at_most(short, limit).unwrap_or_default();
            assert_eq!(got.len(), limit);
        }
    }

    /// A regular file longer than the limit is refused (from its length,
    /// before it is read); one at the limit is read whole.
    #[test]
    fn a_long_regular_file_is_refused_before_reading() {
        let path = std::env::temp_dir().join(format!("munav-read-capped-{}", std::process::id()));
        let written = std::fs::write(&path, vec![b'x'; 5000]);
        assert!(written.is_ok(), "{written:?}");
        let got = super::read_capped(&path, false, 4999, "f");
        let ok = super::read_capped(&path, false, 5000, "f");
        let _ = std::fs::remove_file(&path);
        assert_eq!(
            got.err().map(|e| e.0),
            Some("f: larger than the limit of 4999 bytes (0 MiB)".to_owned())
        );
        assert_eq!(ok.ok().map(|b| b.len()), Some(5000));
    }
    use super::*;

    #[test]
    fn the_command_definition_is_consistent() {
        use clap::CommandFactory;
        Cli::command().debug_assert();
    }

    /// A seeded property test of the parser: 20 000 command lines built
    /// from the CLI's own words, typos, values and hostile bytes parse or
    /// are refused on one line, never panic, and never in Rust's words
    /// (`invalid digit found in string`, `1..18446744073709551615`, which
    /// the number options said).
    #[test]
    fn any_command_line_parses_or_is_refused_on_one_line() {
        use std::os::unix::ffi::OsStringExt;
        let words: &[&str] = &[
            "presets",
            "preset",
            "run",
            "bench",
            "experiments",
            "completions",
            "help",
            "-",
            "--set",
            "--set=n=3",
            "n=3",
            "--algo",
            "--algo=munav",
            "munav",
            "bug2-left",
            "apf",
            "--max-steps",
            "-3",
            "10",
            "1e99",
            "--json",
            "--quick",
            "--family",
            "--out",
            "--help",
            "-h",
            "--version",
            "-V",
            "bash",
            "zsh",
            "spirals",
            "rooms",
            "",
            "=",
            "--",
            "--=",
            "-x",
            "a\nb",
            "\u{202e}",
            "--set=",
            "x=y=z",
            "import",
            "validate",
            "scen",
            "x.map",
            "--cell",
            "--threshold",
            "--index",
            "--scen",
            "--every",
            "--seed",
            "--noise-level",
            "--buckets",
            "--start",
            "0,a",
            "0",
            "-1",
            "1.5",
            "1e3",
            "nan",
            "abc",
            "99999999999999999999999",
        ];
        let mut next = super::xorshift::xorshift64(0x9e37_79b9_7f4a_7c15);
        let mut refused = 0;
        for _ in 0..20_000 {
            let len = (next() % 6) as usize;
            let mut args = vec![OsString::from("munav")];
            for _ in 0..len {
                let r = next();
                let word = if r % 10 == 0 {
                    // Raw bytes, invalid UTF-8 included.
                    let bytes: Vec<u8> = (0..(r >> 8) % 6).map(|k| (r >> (k * 8)) as u8).collect();
                    OsString::from_vec(bytes)
                } else {
                    OsString::from(words[(r >> 4) as usize % words.len()])
                };
                args.push(word);
            }
            if let Err(message) = check_args(args.clone()) {
                refused += 1;
                assert!(
                    !message.contains('\n') && !message.is_empty(),
                    "{args:?}: {message:?}"
                );
                for rust in [
                    "literal",
                    "digit found",
                    "target type",
                    "empty string",
                    "..",
                    "f64",
                    "u64",
                    "usize",
                ] {
                    assert!(!message.contains(rust), "{args:?}: {message:?}");
                }
            }
        }
        assert!(
            refused > 1000,
            "only {refused} refusals: the generator is too tame"
        );
    }

    #[test]
    fn control_characters_are_escaped() {
        assert_eq!(one_line("a\nb\t\u{1b}c"), "a\\nb\\t\\u{001b}c");
    }

    #[test]
    fn a_long_message_is_cut() {
        let long = format!("--algo: {}", "x".repeat(100_000));
        let line = one_line(&long);
        assert_eq!(line.chars().count(), MAX_MESSAGE_CHARS + 1);
        assert!(line.ends_with('…') && line.starts_with("--algo: x"));
        let args = ["munav", "run", "--algo", &"x".repeat(100_000), "f"].map(OsString::from);
        let message = check_args(args).err().unwrap_or_default();
        assert!(message.starts_with("invalid value 'xxx"), "{message}");
        assert!(
            message.chars().count() <= MAX_MESSAGE_CHARS + 1,
            "{}",
            message.len()
        );
    }
}
