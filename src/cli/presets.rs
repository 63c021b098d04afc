//! `munav presets` and `munav preset NAME [--set KEY=VALUE]...`.

use clap::Args;
use clap::builder::PossibleValuesParser;
use munav::scenario::presets as generators;

use super::{Refused, emit};

/// `munav presets [NAME]`.
#[derive(Debug, Args)]
pub struct PresetsArgs {
    /// A family: print what it is and, for each parameter, its default,
    /// its range and what it means (its unit).
    #[arg(value_name = "NAME", value_parser = PossibleValuesParser::new(generators::ALL_NAMES))]
    name: Option<String>,
}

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

/// Whether the decimal `text` (`12`, `-1.50e3`, `.5`, `1e-400`) is a whole
/// number, from its digits rather than from the f64 read from it (which
/// rounds `1e-400` to 0 and `0.99999999999999999999` to 1); `None` for a
/// text that is not a decimal (`inf`, `NaN`).
pub(crate) fn decimal_is_whole(text: &str) -> Option<bool> {
    let unsigned = text.strip_prefix(['+', '-']).unwrap_or(text);
    let (mantissa, exponent) = match unsigned.split_once(['e', 'E']) {
        Some((m, e)) => (m, Some(e)),
        None => (unsigned, None),
    };
    let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
    let decimal = |d: &str| d.bytes().all(|b| b.is_ascii_digit());
    if int.len() + frac.len() == 0 || !decimal(int) || !decimal(frac) {
        return None;
    }
    // The digits' value is DIGITS × 10^(exponent − frac.len()); whole when
    // that power, raised by the trailing zeros, is ≥ 0, or the digits are 0.
    let exponent: i128 = match exponent {
        None => 0,
        Some(e) => {
            let digits = e.strip_prefix(['+', '-']).unwrap_or(e);
            if digits.is_empty() || !decimal(digits) {
                return None;
            }
            // Past i128's range only the sign matters; capped at half of
            // it, so that the sum below cannot overflow (`10e` then
            // i128::MAX's 39 digits panicked in a debug build).
            let magnitude = digits
                .parse::<i128>()
                .map_or(i128::MAX / 2, |m| m.min(i128::MAX / 2));
            if e.starts_with('-') {
                -magnitude
            } else {
                magnitude
            }
        }
    };
    let digits = format!("{int}{frac}");
    let significant = digits.trim_end_matches('0');
    if significant.trim_start_matches('0').is_empty() {
        return Some(true);
    }
    let trailing = (digits.len() - significant.len()) as i128;
    Some(exponent - frac.len() as i128 + trailing >= 0)
}

/// Refuses a value whose text and f64 disagree where it matters, quoting
/// the user's text (the generator quotes the f64): out of the parameter's
/// range (`distance=1e-400`, read as 0, was `0 is out of range`), not whole
/// for a whole-number parameter (`seed=1e-400` was taken as seed 0), a
/// whole number past 2^53 that the f64 rounds (`seed=9007199254740993`).
/// Unknown keys and values that are not decimals (`inf`, `nan`) are left
/// to the generator.
fn check_text(name: &str, set: &Setting) -> Result<(), Refused> {
    use munav::error::Number;
    let spec = generators::presets()
        .iter()
        .find(|p| p.name == name)
        .and_then(|p| p.params.iter().find(|s| s.name == set.key));
    let Some(spec) = spec else {
        return Ok(());
    };
    let Some(whole) = decimal_is_whole(&set.text) else {
        return Ok(());
    };
    // A decimal past f64's range (`n=1e309`, read as ∞) is out of the
    // parameter's range like any other: it said `must be a finite number`.
    let (key, text, value) = (&set.key, &set.text, set.value);
    if value < spec.min || value > spec.max || (whole && inexact_whole(text, value)) {
        // A whole number the f64 rounds is outside every range today
        // (all are within 2^53); the message then says so as a range.
        if value <= spec.min || value >= spec.max {
            return Err(Refused(format!(
                "preset: {name}.{key}: {text} is out of range [{}, {}]",
                Number(spec.min),
                Number(spec.max)
            )));
        }
        return Err(Refused(format!(
            "preset: {name}.{key}: {text} has more digits than a number holds exactly (whole numbers past 2^53 = 9007199254740992 are rounded)"
        )));
    }
    if spec.integer && !whole {
        return Err(Refused(format!(
            "preset: {name}.{key}: must be a whole number, got {text}"
        )));
    }
    Ok(())
}

/// Whether `text`, a whole number in decimal, is not exactly `value`, the
/// f64 read from it.
fn inexact_whole(text: &str, value: f64) -> bool {
    let digits = text.strip_prefix(['+', '-']).unwrap_or(text);
    if !digits.bytes().all(|b| b.is_ascii_digit()) {
        // `1e3`, `5.0`: whole, and at most a few digits long in any range
        // a parameter has; the range check sees a rounded one.
        return false;
    }
    // Past i128 (39 digits) it cannot be exact: f64 holds no such integer
    // below 2^127 that is not also an i128.
    !text
        .strip_prefix('+')
        .unwrap_or(text)
        .parse::<i128>()
        .is_ok_and(|whole| value as i128 == whole)
}

/// Lists every family with its parameters' defaults, one per line.
pub fn list(args: PresetsArgs) -> Result<(), Refused> {
    if let Some(name) = args.name {
        return describe(&name);
    }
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

/// Prints family `name`'s description and one line per parameter:
/// `KEY=DEFAULT`, its range (whole numbers or not) and its meaning.
fn describe(name: &str) -> Result<(), Refused> {
    let Some(p) = generators::presets().iter().find(|p| p.name == name) else {
        return Err(Refused(format!("unknown family {name:?}")));
    };
    emit(&format!("{}: {}", p.name, p.doc))?;
    let keys: Vec<String> = p
        .params
        .iter()
        .map(|s| format!("{}={}", s.name, s.default))
        .collect();
    let width = keys.iter().map(|k| k.chars().count()).max().unwrap_or(0);
    for (spec, key) in p.params.iter().zip(&keys) {
        let kind = if spec.integer {
            "a whole number"
        } else {
            "a number"
        };
        emit(&format!(
            "  {key:width$}  {kind} in [{}, {}]: {}",
            spec.min, spec.max, spec.doc
        ))?;
    }
    if p.params.is_empty() {
        emit("  (no parameters)")?;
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
        check_text(&args.name, set)?;
    }
    let pairs: Vec<(String, f64)> = args
        .set
        .into_iter()
        .map(|set| (set.key, set.value))
        .collect();
    let scenario = generators::generate(&args.name, &pairs)?;
    emit(&scenario.to_json())
}

#[cfg(test)]
mod tests {
    use super::decimal_is_whole;

    #[test]
    fn wholeness_is_read_from_the_digits() {
        for whole in [
            "0",
            "-0",
            "+7",
            "5.",
            "5.000",
            "1e3",
            "1.5e1",
            "150e-1",
            ".5e1",
            "0e-400",
            "0.0e99999999999999999999999999999999999999999",
            "1e99999999999999999999999999999999999999999",
            // Exponents of i128::MAX and −i128::MAX, digits that still move
            // the power.
            "10e170141183460469231731687303715884105727",
        ] {
            assert_eq!(decimal_is_whole(whole), Some(true), "{whole}");
        }
        for fraction in [
            ".5",
            "1.5",
            "1e-400",
            "-1e-1",
            "15e-1",
            "0.99999999999999999999",
            "1e-99999999999999999999999999999999999999999",
            "1.5e-170141183460469231731687303715884105727",
        ] {
            assert_eq!(decimal_is_whole(fraction), Some(false), "{fraction}");
        }
        for other in [
            "inf",
            "-infinity",
            "NaN",
            "",
            ".",
            "e5",
            "1e",
            "1e+",
            "0x10",
            "1_0",
        ] {
            assert_eq!(decimal_is_whole(other), None, "{other}");
        }
    }
}
