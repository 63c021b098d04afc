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
    set: Vec<(String, f64)>,
}

fn parse_set(pair: &str) -> Result<(String, f64), String> {
    let (key, value) = pair
        .split_once('=')
        .ok_or_else(|| format!("expects key=value, got {pair:?}"))?;
    let value: f64 = value
        .parse()
        .map_err(|_| format!("{key}: {value:?} is not a number"))?;
    Ok((key.to_owned(), value))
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
    for (k, (key, value)) in args.set.iter().enumerate() {
        if let Some((_, first)) = args.set[..k].iter().find(|(other, _)| other == key) {
            return Err(Refused(format!(
                "--set: {key} is given twice ({key}={first}, then {key}={value})"
            )));
        }
    }
    let scenario = generators::generate(&args.name, &args.set)?;
    emit(&scenario.to_json())
}
