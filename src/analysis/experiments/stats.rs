//! Ω and the other statistics, as pure functions of step counts.

use super::*;

/// Steps to the goal of the three compared runs of one case; `None` for a
/// run that did not reach the goal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct CaseSteps {
    /// µNav's ω.
    pub munav: Option<u64>,
    /// Bug2-left's ω.
    pub bug2_left: Option<u64>,
    /// Bug2-right's ω.
    pub bug2_right: Option<u64>,
}

/// Ω of one case: ω_µNav / ((ω_Bug2-left + ω_Bug2-right) / 2); `None`
/// unless all three reached the goal (and Bug2 took at least one step).
pub fn case_omega(c: &CaseSteps) -> Option<f64> {
    let (m, l, r) = (c.munav?, c.bug2_left?, c.bug2_right?);
    let bug2 = (l as f64 + r as f64) / 2.0;
    (bug2 > 0.0).then(|| m as f64 / bug2)
}

/// Summary of a row (or a noise level) over its cases.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct RowStats {
    /// Mean of [`case_omega`] over the cases where it exists; `None` if none.
    pub omega: Option<f64>,
    /// Sample standard deviation of the per-case Ω (0 with fewer than 2).
    pub omega_std: f64,
    /// Median of the per-case Ω; `None` if no case entered Ω. Robust to the
    /// few cases where one algorithm loops for long.
    pub omega_median: Option<f64>,
    /// Number of cases.
    pub cases: usize,
    /// Number of cases entering Ω (all three runs reached the goal).
    pub cases_in_omega: usize,
    /// Fraction of cases in which µNav reached the goal, in [0, 1].
    pub munav_success: f64,
    /// Fraction of Bug2 runs (left and right, two per case) that reached
    /// the goal, in [0, 1].
    pub bug2_success: f64,
}

/// Ω and success rates over a set of cases (see the module docs).
pub fn row_stats(cases: &[CaseSteps]) -> RowStats {
    let ratios: Vec<f64> = cases.iter().filter_map(case_omega).collect();
    let n = ratios.len();
    let omega = mean(&ratios);
    let omega_std = match omega {
        Some(mean) if n > 1 => {
            (ratios.iter().map(|r| (r - mean) * (r - mean)).sum::<f64>() / (n - 1) as f64).sqrt()
        }
        _ => 0.0,
    };
    let total = cases.len();
    let frac = |k: usize, of: usize| if of == 0 { 0.0 } else { k as f64 / of as f64 };
    let munav_ok = cases.iter().filter(|c| c.munav.is_some()).count();
    let bug2_ok = cases
        .iter()
        .map(|c| usize::from(c.bug2_left.is_some()) + usize::from(c.bug2_right.is_some()))
        .sum();
    RowStats {
        omega,
        omega_std,
        omega_median: median(&ratios),
        cases: total,
        cases_in_omega: n,
        munav_success: frac(munav_ok, total),
        bug2_success: frac(bug2_ok, 2 * total),
    }
}

/// Least-squares slope of `y` against `x`; `None` with fewer than two
/// distinct `x`.
pub fn slope(points: &[(f64, f64)]) -> Option<f64> {
    let n = points.len() as f64;
    if points.len() < 2 {
        return None;
    }
    let mx = points.iter().map(|p| p.0).sum::<f64>() / n;
    let my = points.iter().map(|p| p.1).sum::<f64>() / n;
    let sxx: f64 = points.iter().map(|p| (p.0 - mx) * (p.0 - mx)).sum();
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    (sxx > 0.0).then(|| sxy / sxx)
}

/// The arithmetic mean; `None` of no values.
pub(super) fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// Median of finite values; `None` for none.
pub fn median(values: &[f64]) -> Option<f64> {
    let mut v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    v.sort_by(f64::total_cmp);
    let n = v.len();
    match n {
        0 => None,
        _ if n % 2 == 1 => v.get(n / 2).copied(),
        _ => Some(0.5 * (v.get(n / 2 - 1)? + v.get(n / 2)?)),
    }
}
