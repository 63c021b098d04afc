//! `munav import FILE [--cell M] [--scen FILE --index K | --start C,R --goal C,R]`
//! and `munav validate FILE`: occupancy maps in, scenarios out.

use std::path::{Path, PathBuf};

use clap::Args;
use clap::builder::PossibleValuesParser;
use munav::Scenario;
use munav::scenario::import::movingai::{ScenEntry, check_scen, parse_scen};
use munav::scenario::import::{GridMap, Kind, KindOption, Options, import, ros, size_field};
use unicode_normalization::UnicodeNormalization as _;

use super::{Refused, emit, is_stdin};

/// The importers' options, shared by `import` and `scen`.
#[derive(Debug, Args)]
pub struct MapOptions {
    /// The file's format; by default from its extension (`.map`,
    /// `.yaml`/`.yml`, `.pgm`/`.png`), and for `import`, `scen` and
    /// `validate` a file whose name does not say (`-`, no extension) from
    /// its first bytes.
    #[arg(long, value_name = "KIND", value_parser = PossibleValuesParser::new(Kind::ALL.map(Kind::name)))]
    kind: Option<String>,
    /// Side of a cell (m); default 1 m for MovingAI maps and pictures, the
    /// YAML's `resolution` for ROS maps.
    #[arg(long, value_name = "M", value_parser = super::number, allow_negative_numbers = true)]
    cell: Option<f64>,
    /// Pictures: brightness (fraction of white) below which a pixel is an
    /// obstacle (default 0.5).
    #[arg(long, value_name = "T", value_parser = super::number, allow_negative_numbers = true)]
    threshold: Option<f64>,
    /// Pictures: light pixels are obstacles instead of dark ones.
    #[arg(long)]
    invert: bool,
    /// ROS maps: unknown cells are free instead of obstacles.
    #[arg(long)]
    unknown_free: bool,
}

/// `munav import`.
#[derive(Debug, Args)]
pub struct ImportArgs {
    /// The map: MovingAI `.map`, ROS `.yaml` (its image is read from beside
    /// it), or a `.pgm`/`.png` picture; `-` for standard input (a ROS
    /// map's image is then read from the current directory).
    #[arg(value_name = "FILE")]
    file: PathBuf,
    #[command(flatten)]
    options: MapOptions,
    /// Take the start and goal from this MovingAI `.scen` file...
    #[arg(long, value_name = "FILE", requires = "index", conflicts_with_all = ["start", "goal"])]
    scen: Option<PathBuf>,
    /// ...its K-th problem (from 0). The scenario's step budget is then at
    /// least 50 × the problem's optimal length at full speed (at most
    /// 10,000,000 steps, the format's limit).
    #[arg(long, value_name = "K", requires = "scen", value_parser = super::index, allow_negative_numbers = true)]
    index: Option<usize>,
    /// Start cell `COLUMN,ROW`, counted as in the file (row 0 at the top);
    /// the robot starts at the cell's centre. Default: of the cells at
    /// least 1 m from every wall (on a map with none, those clear of the
    /// default robot), the first from the bottom-left of their largest
    /// connected region.
    #[arg(long, value_name = "C,R", value_parser = parse_cell, requires = "goal")]
    start: Option<(usize, usize)>,
    /// Goal cell `COLUMN,ROW`. Default: the cell of the start's region
    /// farthest from it (in steps between side-adjacent cells).
    #[arg(long, value_name = "C,R", value_parser = parse_cell, requires = "start")]
    goal: Option<(usize, usize)>,
}

/// `munav validate`.
#[derive(Debug, Args)]
pub struct ValidateArgs {
    /// A scenario (JSON, or `-` for standard input) or a map file (`.map`,
    /// `.scen`, `.yaml`, `.pgm`, `.png`). A map is checked as `munav
    /// import` (with the same options) reads it: it must hold a default
    /// start and goal for the robot.
    #[arg(value_name = "FILE|-")]
    file: PathBuf,
    #[command(flatten)]
    options: MapOptions,
}

/// A cell `COLUMN,ROW`: whole numbers ≥ 0, written as the other number
/// options may be (`1e3`); `-1,2` reaches here (`--start -1,2` is joined
/// as `--start=-1,2` before clap reads it), where clap said `unexpected
/// argument '-1' found`.
fn parse_cell(text: &str) -> Result<(usize, usize), String> {
    let (c, r) = text
        .split_once(',')
        .ok_or_else(|| format!("expects COLUMN,ROW, got {text:?}"))?;
    let num = |v: &str| {
        super::index(v).map_err(|_| format!("{v:?} is not a cell index (a whole number ≥ 0)"))
    };
    Ok((num(c)?, num(r)?))
}

fn quoted(path: &Path) -> String {
    format!("{:?}", path.display().to_string())
}

/// A map or `.scen` file's bytes, or standard input's for `-` (`cat m.map
/// | munav import - --kind movingai` said `"-": No such file or
/// directory`, though `run -` and `validate -` read it).
fn read_bytes(path: &Path) -> Result<Vec<u8>, Refused> {
    read_map_file(path, true, &quoted(path))
}

/// A map, `.scen` or ROS image file's bytes (`source` names it), refused
/// when empty: a file emptied by mistake (`munav import m.map > m.map`
/// empties it before munav reads it) said `truncated header`, `not a PGM
/// (P5 or P2) or PNG picture` or `a .scen file starts with version 1`.
fn read_map_file(path: &Path, stdin: bool, source: &str) -> Result<Vec<u8>, Refused> {
    let bytes = super::read_capped(path, stdin, munav::scenario::import::MAX_FILE_BYTES, source)?;
    if bytes.is_empty() {
        return Err(Refused(format!("{source}: the file is empty")));
    }
    Ok(bytes)
}

/// The file `path`'s `bytes` as UTF-8 text, or a refusal that names the
/// file and says what the bytes are (`munav::error::not_utf8`).
fn utf8_text<'a>(path: &Path, bytes: &'a [u8]) -> Result<&'a str, Refused> {
    std::str::from_utf8(bytes).map_err(|e| {
        Refused(format!(
            "{}: {}",
            quoted(path),
            munav::error::not_utf8(bytes, &e)
        ))
    })
}

/// The map file's format as its name or the command line says it:
/// `--kind`, or from its extension; `None` when neither says (`-`, a name
/// without a map extension): its content then tells ([`sniff`]).
fn kind_named(path: &Path, options: &MapOptions) -> Result<Option<Kind>, Refused> {
    if let Some(k) = &options.kind {
        return Kind::from_name(k)
            .map(Some)
            .ok_or_else(|| Refused(format!("--kind: unknown kind {k:?}")));
    }
    let name = path.to_string_lossy().to_ascii_lowercase();
    if name.ends_with(".scen") {
        // `munav scen r.scen r.map`: the two files swapped.
        return Err(swapped_scen(path));
    }
    Ok(Kind::from_file_name(&name))
}

/// The refusal of a MovingAI `.scen` file given where the map is expected.
fn swapped_scen(path: &Path) -> Refused {
    Refused(format!(
        "{}: a MovingAI .scen file where the map is expected (`munav scen MAP SCEN`, `munav import MAP --scen SCEN`)",
        quoted(path)
    ))
}

/// What a file is by its first bytes, when it is one of the files the
/// importers read: a PNG's signature, a PGM's magic number, a MovingAI
/// header's `type` line or a `.scen`'s `version` line, a ROS YAML's
/// `image` key. `munav import` and `munav scen` read a map whose name
/// does not say its kind (`-`, no extension) by it, as `munav run` names
/// a map given as a scenario by it (`import -` without `--kind` said
/// `unknown map format`).
pub(crate) enum Sniffed {
    /// A map of this kind, described (`a MovingAI map`).
    Map(Kind, &'static str),
    /// A MovingAI `.scen` file.
    Scen,
}

/// What `bytes` are ([`Sniffed`]), `None` for anything else.
pub(crate) fn sniff(bytes: &[u8]) -> Option<Sniffed> {
    let head = String::from_utf8_lossy(bytes.get(..4096).unwrap_or(bytes));
    let head = head.trim_start_matches('\u{feff}');
    let word = head.split_whitespace().next().unwrap_or("");
    Some(if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        Sniffed::Map(Kind::Image, "a PNG picture")
    } else if matches!(word, "P2" | "P5") {
        Sniffed::Map(Kind::Image, "a PGM picture")
    } else if word == "type" {
        Sniffed::Map(Kind::MovingAi, "a MovingAI map")
    } else if word == "version" {
        Sniffed::Scen
    } else if head.lines().any(|l| l.trim_start().starts_with("image:")) {
        Sniffed::Map(Kind::Ros, "a ROS map YAML")
    } else {
        return None;
    })
}

/// The importers' options of the command line's.
fn options_of(options: &MapOptions) -> Options {
    Options {
        cell: options.cell,
        threshold: options
            .threshold
            .unwrap_or_else(|| Options::default().threshold),
        invert: options.invert,
        unknown_free: options.unknown_free,
    }
}

/// Reads and imports a map file (a ROS YAML's image from beside it).
pub fn read_map(path: &Path, options: &MapOptions) -> Result<(GridMap, Kind), Refused> {
    read_map_from(path, options, None)
}

/// [`read_map`] of the file's `bytes` when they were already read
/// (standard input, which can be read only once), else of the file.
fn read_map_from(
    path: &Path,
    options: &MapOptions,
    bytes: Option<Vec<u8>>,
) -> Result<(GridMap, Kind), Refused> {
    let named = kind_named(path, options)?;
    let opts = options_of(options);
    // The options first, by their flags (`--cell: must be a number > 0`),
    // not after the file as if it were at fault.
    opts.check().map_err(|e| Refused(format!("--{e}")))?;
    if let Some(kind) = named {
        refuse_foreign_options(path, kind, options)?;
    }
    let bytes = match bytes {
        Some(bytes) if bytes.is_empty() => {
            return Err(Refused(format!("{}: the file is empty", quoted(path))));
        }
        Some(bytes) => bytes,
        None => read_bytes(path)?,
    };
    let (kind, why) = match named {
        Some(kind) if options.kind.is_some() => (kind, "--kind"),
        Some(kind) => (kind, "its extension"),
        None => match sniff(&bytes) {
            Some(Sniffed::Map(kind, _)) => {
                refuse_foreign_options(path, kind, options)?;
                (kind, "its content")
            }
            Some(Sniffed::Scen) => return Err(swapped_scen(path)),
            None => {
                return Err(Refused(format!(
                    "{}: unknown map format (not a MovingAI map, ROS map YAML, PGM or PNG by its name or its content; --kind names it)",
                    quoted(path)
                )));
            }
        },
    };
    // A text format's file that is not text says what it was read as, and
    // why: a picture given `--kind ros` said only `not UTF-8 text (…)`.
    // Checked here, by the decoding's own error, not by looking for its
    // words in a message that also quotes the path and the file.
    let text_format = match kind {
        Kind::MovingAi => Some("a MovingAI map"),
        Kind::Ros => Some("a ROS map YAML"),
        Kind::Image => None,
    };
    let text = if let Some(name) = text_format {
        Some(utf8_text(path, &bytes).map_err(|Refused(message)| {
            Refused(format!("{message}; it was read as {name} (from {why})"))
        })?)
    } else {
        None
    };
    let at = |e: munav::scenario::import::ImportError| Refused(format!("{}: {e}", quoted(path)));
    let image = if let (Kind::Ros, Some(text)) = (kind, text) {
        let name = ros::image_name(text).map_err(at)?;
        let image_path = path.parent().unwrap_or(Path::new(".")).join(&name);
        let source = format!("{}: image: {}", quoted(path), quoted(&image_path));
        // Never standard input (`image: -`): a file beside the YAML (in
        // the current directory for a YAML read from standard input).
        let image = read_map_file(&image_path, false, &source)?;
        Some(image)
    } else {
        None
    };
    Ok((
        import(kind, &bytes, image.as_deref(), &opts).map_err(at)?,
        kind,
    ))
}

/// The map options of the command line (`--kind` aside), each with
/// whether it was given and, for one that a single kind of map reads, that
/// option (`--cell` is for every kind).
fn map_flags(o: &MapOptions) -> [(&'static str, bool, Option<KindOption>); 4] {
    [
        ("--cell", o.cell.is_some(), None),
        (
            "--threshold",
            o.threshold.is_some(),
            Some(KindOption::Threshold),
        ),
        ("--invert", o.invert, Some(KindOption::Invert)),
        (
            "--unknown-free",
            o.unknown_free,
            Some(KindOption::UnknownFree),
        ),
    ]
}

/// Refuses a map option that a file of `kind` does not read, rather than
/// ignoring it: `--threshold` and `--invert` are for pictures,
/// `--unknown-free` for ROS maps (`--cell` is for every kind).
fn refuse_foreign_options(path: &Path, kind: Kind, options: &MapOptions) -> Result<(), Refused> {
    let foreign = map_flags(options)
        .into_iter()
        .find_map(|(flag, given, only)| {
            let wanted = only?.kind();
            (given && wanted != kind).then_some((flag, wanted))
        });
    let Some((option, wanted)) = foreign else {
        return Ok(());
    };
    let name = |k: Kind| match k {
        Kind::MovingAi => "a MovingAI map",
        Kind::Ros => "a ROS map (.yaml)",
        Kind::Image => "a picture (.pgm, .png)",
    };
    Err(Refused(format!(
        "{option}: is for {}, and {} is read as {}",
        name(wanted),
        quoted(path),
        name(kind)
    )))
}

/// Reads a `.scen` file and checks it against the map read from
/// `map_path`: its size, its cells, and the map each problem names (a
/// path in the file, compared by its file name without the extension, so
/// that `office.scen`'s `office.map` is `office.png` too).
pub fn read_scen(
    path: &Path,
    map_path: &Path,
    map: &GridMap,
) -> Result<Vec<munav::scenario::import::movingai::ScenEntry>, Refused> {
    let bytes = read_bytes(path)?;
    let text = utf8_text(path, &bytes)?;
    let at = |e: munav::scenario::import::ImportError| Refused(format!("{}: {e}", quoted(path)));
    let entries = parse_scen(text).map_err(at)?;
    check_scen(&entries, map.width(), map.height()).map_err(at)?;
    // Compared composed (NFC) and without case: a file name macOS wrote
    // decomposed (`ra\u{308}ume.map`) is the `räume.map` a .scen names.
    let stem = |p: &Path| {
        p.file_stem()
            .map(|s| s.to_string_lossy().nfc().collect::<String>().to_lowercase())
            .unwrap_or_default()
    };
    if is_stdin(map_path) || read_once(map_path) {
        // A map from standard input or a pipe (`<(gunzip -c m.map.gz)`,
        // named `/dev/fd/63`) has no name to compare.
        return Ok(entries);
    }
    let ours = stem(map_path);
    // A name as written in the file, with `/` or `\` between directories.
    let named = |e: &ScenEntry| {
        let file = e.map.rsplit(['/', '\\']).next().unwrap_or(&e.map);
        stem(Path::new(file))
    };
    if let Some((k, e)) = entries.iter().enumerate().find(|(_, e)| named(e) != ours) {
        return Err(Refused(format!(
            "{}: problem {k} is for the map {}, not {} (a .scen names the map it was made for: rename the map file if it is that map)",
            quoted(path),
            munav::error::Quoted(munav::error::first_chars(
                &e.map,
                munav::error::MAX_QUOTED_CHARS
            )),
            quoted(map_path.file_name().map_or(map_path, Path::new))
        )));
    }
    Ok(entries)
}

/// The scenario of one `.scen` problem on `map`, with its step budget
/// ([`GridMap::problem_scenario`], as the page's `importMap`).
pub fn problem_scenario(map: &GridMap, e: &ScenEntry) -> Result<Scenario, Refused> {
    Ok(map.problem_scenario(e)?)
}

/// Imports a map and prints a scenario on it.
pub fn run(args: ImportArgs) -> Result<(), Refused> {
    if is_stdin(&args.file) && args.scen.as_deref().is_some_and(is_stdin) {
        return Err(Refused(
            "--scen: FILE and --scen are both `-`: standard input can be only one of them".into(),
        ));
    }
    let (map, kind) = read_map(&args.file, &args.options)?;
    let (scenario, cells) = match (&args.scen, args.index, args.start, args.goal) {
        (Some(scen), Some(k), _, _) => {
            let entries = read_scen(scen, &args.file, &map)?;
            let e = entries.get(k).ok_or_else(|| {
                Refused(format!(
                    "--index: {k} is past the last problem of {} (it has {})",
                    quoted(scen),
                    entries.len()
                ))
            })?;
            (problem_scenario(&map, e)?, (e.start, e.goal))
        }
        (_, _, Some(s), Some(g)) => (map.scenario(s, g)?, (s, g)),
        _ => default_scenario(&args.file, &args.options, kind, &map)?,
    };
    if let Err(e) = scenario.validate() {
        // On a map where the robot fits nowhere, the cell size is at fault.
        refuse_if_no_robot_fits(&args.file, &args.options, kind, &map)?;
        return Err(map.placement_error(&scenario, cells, &e).into());
    }
    emit(&scenario.to_json())
}

/// The scenario `munav import` makes of `map` without `--start`/`--goal`
/// or `--scen`, validated, with its cells (start, goal), or the refusal:
/// no cell clear enough for the robot (naming the cell size to change), or
/// the scenario's problem.
fn default_scenario(
    file: &Path,
    options: &MapOptions,
    kind: Kind,
    map: &GridMap,
) -> Result<(Scenario, munav::scenario::import::CellPair), Refused> {
    let pair = map
        .roomy_pair()
        .ok_or_else(|| no_room_for_a_robot(file, options, kind, map))?;
    let scenario = map.scenario(pair.0, pair.1)?;
    scenario.validate()?;
    Ok((scenario, pair))
}

/// Refuses `map` when the default robot fits on none of its cells
/// ([`GridMap::fits_no_robot`]), with the message `munav import` gives for
/// a map without a default start (naming the cell size to change): `munav
/// scen --cell 1e-300` ran every problem and reported each as invalid, and
/// `import --start`/`--scen` said only `start: start position is closer
/// to the arena walls than the robot radius`.
pub fn refuse_if_no_robot_fits(
    file: &Path,
    options: &MapOptions,
    kind: Kind,
    map: &GridMap,
) -> Result<(), Refused> {
    if map.fits_no_robot() {
        Err(no_room_for_a_robot(file, options, kind, map))
    } else {
        Ok(())
    }
}

/// The refusal of a map with no room for the robot, naming the cell size
/// to change as the map's kind (`kind`) has it (a ROS map's `resolution`).
fn no_room_for_a_robot(file: &Path, options: &MapOptions, kind: Kind, map: &GridMap) -> Refused {
    let field = size_field(kind, &options_of(options));
    Refused(format!(
        "{}: {}",
        quoted(file),
        map.no_pair_error_for(field)
    ))
}

/// The first map option given (`--cell`, `--threshold`, `--invert`,
/// `--unknown-free`), if any: `--kind` aside, what a file that is not a map
/// would ignore.
fn given_map_option(o: &MapOptions) -> Option<&'static str> {
    map_flags(o)
        .into_iter()
        .find_map(|(flag, given, _)| given.then_some(flag))
}

/// Validates a scenario or a map file: exit 0 with `ok`, or 2 with the
/// first problem. A file whose name says neither (`-`, no extension) is
/// read by its first bytes ([`sniff`]), as `munav import` reads it: a map
/// on standard input was refused as `not a scenario (JSON)`, with a tip
/// to run `munav import` on it.
pub fn validate(args: ValidateArgs) -> Result<(), Refused> {
    let name = args.file.to_string_lossy().to_ascii_lowercase();
    let named = name.ends_with(".scen")
        || args.options.kind.is_some()
        || Kind::from_file_name(&name).is_some();
    let source = if is_stdin(&args.file) {
        "standard input".to_owned()
    } else {
        quoted(&args.file)
    };
    let (what, bytes) = if named {
        (None, None)
    } else if is_stdin(&args.file) || read_once(&args.file) {
        // Read once; a scenario's limit is checked below.
        let bytes = read_sniffed(&args.file, &source)?;
        (sniff(&bytes), Some(bytes))
    } else {
        // A file is read again by what reads it: its first bytes only.
        (sniff(&file_head(&args.file)), None)
    };
    match what {
        Some(Sniffed::Scen) => return validate_scen(&args, bytes),
        Some(Sniffed::Map(..)) => return validate_map(&args, bytes),
        None if name.ends_with(".scen") => return validate_scen(&args, bytes),
        None if named => return validate_map(&args, bytes),
        None => {}
    }
    let scenario: Scenario = match bytes {
        Some(bytes) => {
            let limit = munav::scenario::limits::MAX_JSON_BYTES;
            if bytes.len() > limit {
                return Err(super::too_large(&source, limit));
            }
            super::run::scenario_of_bytes(&args.file, bytes, None)?
        }
        None => super::run::read_scenario(&args.file)?,
    };
    // A map option on a scenario would be ignored: `ok` for a file the
    // user meant as a map (a name without a map extension).
    if let Some(option) = given_map_option(&args.options) {
        return Err(Refused(format!(
            "{option}: is for a map file, and {} is read as a scenario (JSON): give --kind for a map whose name has no .map, .yaml, .pgm or .png extension",
            quoted(&args.file)
        )));
    }
    let n = scenario.obstacles.len();
    emit(&format!(
        "ok: {n} obstacle{}",
        if n == 1 { "" } else { "s" }
    ))
}

/// The bytes of a file that can be read only once (standard input, a
/// pipe, a device), read up to a scenario's limit, and on up to a map's
/// only when its first bytes are a map's or a `.scen`'s ([`sniff`]): an
/// endless stream that is neither (`validate - < /dev/zero`) is refused
/// after 32 MiB, as `munav run` refuses it, not after 256 MiB (0.44 s and
/// 266 MB).
fn read_sniffed(path: &Path, source: &str) -> Result<Vec<u8>, Refused> {
    let at = |e: std::io::Error| Refused(format!("{source}: {}", munav::error::Io(&e)));
    let mut reader: Box<dyn std::io::Read> = if is_stdin(path) {
        Box::new(std::io::stdin().lock())
    } else {
        Box::new(std::fs::File::open(path).map_err(at)?)
    };
    let json = munav::scenario::limits::MAX_JSON_BYTES;
    let map = munav::scenario::import::MAX_FILE_BYTES;
    let mut bytes = super::read_at_most(&mut reader, json).map_err(at)?;
    if bytes.len() > json && sniff(&bytes).is_some() {
        let rest = super::read_at_most(&mut reader, map - bytes.len()).map_err(at)?;
        bytes.extend_from_slice(&rest);
        if bytes.len() > map {
            return Err(super::too_large(source, map));
        }
    }
    Ok(bytes)
}

/// Whether the file at `path` can be read only once: a pipe, a FIFO or a
/// device (`munav validate <(munav preset blocks)`, `/dev/stdin` fed by a
/// pipe), whose first bytes [`file_head`] would take from what then reads
/// it (`the scenario text is empty`). Not a regular file, a directory or a
/// path that does not exist (what reads it says why).
fn read_once(path: &Path) -> bool {
    std::fs::metadata(path).is_ok_and(|m| !m.is_file() && !m.is_dir())
}

/// The first bytes of the file at `path` (what [`sniff`] reads), empty
/// where it cannot be read: what then reads the whole file says why.
fn file_head(path: &Path) -> Vec<u8> {
    use std::io::Read as _;
    let mut head = Vec::new();
    if let Ok(file) = std::fs::File::open(path) {
        // A directory or an unreadable file: the error is the reader's.
        let _ = file.take(4096).read_to_end(&mut head);
    }
    head
}

/// `munav validate` of a MovingAI `.scen` file (its `bytes` when already
/// read).
fn validate_scen(args: &ValidateArgs, bytes: Option<Vec<u8>>) -> Result<(), Refused> {
    // The options first, as `read_map` checks them: a refusal need not
    // read a file of up to a million problems.
    if let Some(option) = given_map_option(&args.options) {
        return Err(Refused(format!(
            "{option}: is for a map file, and {} is a MovingAI .scen (`munav scen MAP {}` reads the map with it)",
            quoted(&args.file),
            args.file.display()
        )));
    }
    let bytes = match bytes {
        Some(bytes) => bytes,
        None => read_bytes(&args.file)?,
    };
    let text = utf8_text(&args.file, &bytes)?;
    let entries = parse_scen(text).map_err(|e| Refused(format!("{}: {e}", quoted(&args.file))))?;
    // As `munav scen` refuses it: it said `ok: 0 problems`.
    if entries.is_empty() {
        return Err(super::scen::no_problems(&args.file));
    }
    // A .scen names its map but is read alone: say so, rather than
    // an `ok` that `munav scen MAP SCEN` may then refuse.
    let n = entries.len();
    emit(&format!(
        "ok: {n} problem{}, read but not checked against a map (`munav scen MAP {}` checks them on one)",
        if n == 1 { "" } else { "s" },
        args.file.display()
    ))
}

/// `munav validate` of a map file (its `bytes` when already read).
fn validate_map(args: &ValidateArgs, bytes: Option<Vec<u8>>) -> Result<(), Refused> {
    let (map, kind) = read_map_from(&args.file, &args.options, bytes)?;
    let (_, (start, goal)) = default_scenario(&args.file, &args.options, kind, &map)?;
    emit(&format!(
        "ok: {} × {} cells, {} occupied, {} m per cell; munav import's default start cell ({}, {}), goal cell ({}, {})",
        map.width(),
        map.height(),
        map.occupancy.count_occupied(),
        munav::error::Number(map.resolution),
        start.0,
        start.1,
        goal.0,
        goal.1
    ))
}
