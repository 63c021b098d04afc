//! `munav presets` and `munav preset NAME [--set KEY=VALUE]...`.

use clap::Args;
use clap::builder::PossibleValuesParser;
use munav::scenario::presets as generators;

use super::{Refused, emit};

/// `munav presets` takes no arguments.
#[derive(Debug, Args)]
pub struct PresetsArgs {}

/// `munav preset NAME [--set KEY=VALUE]...`.
#[derive(Debug, Args)]
pub struct PresetArgs {
    /// The family (see `munav presets`).
    #[arg(value_name = "NAME", value_parser = PossibleValuesParser::new(generators::ALL_NAMES))]
    name: String,
    /// A generator parameter, e.g. `--set n=3`; repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE", value_parser = parse_set)]
    set: Vec<Setting>,
}

/// One `--set KEY=VALUE`: the number and the text it was read from, which
/// messages quote (a whole number past 2⁵³ is not its f64).
#[derive(Clone, Debug)]
struct Setting {
    key: String,
    value: f64,
    text: String,
}

fn parse_set(pair: &str) -> Result<Setting, String> {
    let (key, text) = pair
        .split_once('=')
        .ok_or_else(|| format!("expects key=value, got {pair:?}"))?;
    let value: f64 = text
        .parse()
        .map_err(|_| format!("{key}: {text:?} is not a number"))?;
    Ok(Setting {
        key: key.to_owned(),
        value,
        text: text.to_owned(),
    })
}

/// Whether `text` is a whole number in digits (`9007199254740993`, `-12`)
/// that `value`, the f64 it was read as, does not hold exactly.
fn inexact_whole(text: &str, value: f64) -> bool {
    let digits = text.strip_prefix(['+', '-']).unwrap_or(text);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return false;
    }
    // Past i128 (39 digits) it cannot be exact: f64 holds no such integer
    // below 2¹²⁷ that is not also an i128.
    text.strip_prefix('+')
        .unwrap_or(text)
        .parse::<i128>()
        .map_or(true, |whole| !value.is_finite() || value as i128 != whole)
}

/// Refuses a whole number that the f64 read from it rounds (an integer past
/// 2⁵³), quoting the user's digits: out of the parameter's range if it is,
/// else as not exact. Other problems are left to the generator.
fn check_exact(name: &str, set: &Setting) -> Result<(), Refused> {
    use munav::error::Number;
    if !inexact_whole(&set.text, set.value) {
        return Ok(());
    }
    let spec = generators::presets()
        .iter()
        .find(|p| p.name == name)
        .and_then(|p| p.params.iter().find(|s| s.name == set.key));
    let Some(spec) = spec else {
        return Ok(());
    };
    let key = &set.key;
    let text = &set.text;
    if set.value <= spec.min || set.value >= spec.max {
        return Err(Refused(format!(
            "{name}.{key}: {text} is out of range [{}, {}]",
            Number(spec.min),
            Number(spec.max)
        )));
    }
    Err(Refused(format!(
        "{name}.{key}: {text} has more digits than a number holds exactly (whole numbers past 2^53 = 9007199254740992 are rounded)"
    )))
}

/// Lists every family with its parameters' defaults, one per line.
pub fn list(_: PresetsArgs) -> Result<(), Refused> {
    for p in generators::presets() {
        let params: Vec<String> = p
            .params
            .iter()
            .map(|s| format!("{}={}", s.name, s.default))
            .collect();
        let line = format!("{} {}", p.name, params.join(" "));
        emit(line.trim_end())?;
    }
    Ok(())
}

/// Prints the generated scenario as JSON. A parameter given twice is
/// refused, as the importers refuse a key given twice: which of the two
/// was meant is not for the tool to guess.
pub fn preset(args: PresetArgs) -> Result<(), Refused> {
    for (k, set) in args.set.iter().enumerate() {
        let key = &set.key;
        if let Some(first) = args.set[..k].iter().find(|other| other.key == *key) {
            return Err(Refused(format!(
                "--set: {key} is given twice ({key}={}, then {key}={})",
                first.text, set.text
            )));
        }
    }
    for set in &args.set {
        check_exact(&args.name, set)?;
    }
    let pairs: Vec<(String, f64)> = args
        .set
        .into_iter()
        .map(|set| (set.key, set.value))
        .collect();
    let scenario = generators::generate(&args.name, &pairs)?;
    emit(&scenario.to_json())
}
