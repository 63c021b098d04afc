//! The one implementation of every transcendental function the crate uses,
//! on every target: the [`libm`] crate (a Rust port of musl's libm).
//!
//! `f64::sin`, `atan2`, `exp`, `ln`, `hypot`… call the platform's C
//! library on a native build (glibc on Linux, whose results may differ from
//! another's in the last bit) and a Rust port of musl on
//! `wasm32-unknown-unknown`. A last-bit difference that feeds a threshold
//! (µNav's switch to boundary following) makes the same scenario run
//! differently in the CLI and in the page. Routing every call through
//! `libm` here makes a native run and a wasm run equal to the last bit
//! (`tests/parity.rs` checks it on a corpus). Square roots and the basic
//! arithmetic are exactly rounded by IEEE 754 on every target and need no
//! wrapper; neither do `floor`, `abs`, `min`, `max`, `clamp`.
//!
//! `clippy.toml` forbids the `std` versions (and nalgebra's rotations and
//! angles, which call them) everywhere else in the crate, so new code
//! cannot reintroduce a platform difference unnoticed.

use nalgebra::Vector2;

/// sin x (x in rad).
#[inline]
pub fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x (x in rad).
#[inline]
pub fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin x, cos x), as `f64::sin_cos`.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// tan x (x in rad).
#[inline]
pub fn tan(x: f64) -> f64 {
    libm::tan(x)
}

/// asin x (rad, in [−π/2, π/2]).
#[inline]
pub fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// acos x (rad, in [0, π]).
#[inline]
pub fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// atan x (rad, in (−π/2, π/2)).
#[inline]
pub fn atan(x: f64) -> f64 {
    libm::atan(x)
}

/// The angle of the vector (x, y) (rad, in (−π, π]), as `y.atan2(x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// eˣ.
#[inline]
pub fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// eˣ − 1, accurate near 0.
#[inline]
pub fn exp_m1(x: f64) -> f64 {
    libm::expm1(x)
}

/// Natural logarithm.
#[inline]
pub fn ln(x: f64) -> f64 {
    libm::log(x)
}

/// ln(1 + x), accurate near 0.
#[inline]
pub fn ln_1p(x: f64) -> f64 {
    libm::log1p(x)
}

/// Base-10 logarithm.
#[inline]
pub fn log10(x: f64) -> f64 {
    libm::log10(x)
}

/// Base-2 logarithm.
#[inline]
pub fn log2(x: f64) -> f64 {
    libm::log2(x)
}

/// xʸ, as `f64::powf`.
#[inline]
pub fn powf(x: f64, y: f64) -> f64 {
    libm::pow(x, y)
}

/// tanh x.
#[inline]
pub fn tanh(x: f64) -> f64 {
    libm::tanh(x)
}

/// √(x² + y²) without overflow or underflow, as `f64::hypot`.
#[inline]
pub fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// `v` rotated by `angle` (rad, counter-clockwise): what
/// `nalgebra::Rotation2::new(angle) * v` computes, with this module's sine
/// and cosine.
#[inline]
pub fn rotate(angle: f64, v: Vector2<f64>) -> Vector2<f64> {
    rotate_by(sin_cos(angle), v)
}

/// [`rotate`] by the angle whose `(sin, cos)` is given (what
/// [`sin_cos`] returned for it): the same result to the last bit, for a
/// caller that rotates several vectors by one angle.
#[inline]
pub fn rotate_by((s, c): (f64, f64), v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// `v` rotated by −`angle`: the inverse of [`rotate`] (what
/// `Rotation2::new(angle).inverse() * v` computes).
#[inline]
pub fn unrotate(angle: f64, v: Vector2<f64>) -> Vector2<f64> {
    unrotate_by(sin_cos(angle), v)
}

/// [`unrotate`] by the angle whose `(sin, cos)` is given (see
/// [`rotate_by`]).
#[inline]
pub fn unrotate_by((s, c): (f64, f64), v: Vector2<f64>) -> Vector2<f64> {
    Vector2::new(c * v.x + s * v.y, c * v.y - s * v.x)
}

/// The angle of `v` (rad, in (−π, π]); 0 for the zero vector.
#[inline]
pub fn angle(v: Vector2<f64>) -> f64 {
    atan2(v.y, v.x)
}

/// The unit vector at `angle` (rad) from the x axis: (cos, sin).
#[inline]
pub fn unit(angle: f64) -> Vector2<f64> {
    let (s, c) = sin_cos(angle);
    Vector2::new(c, s)
}

/// A draw from the standard normal distribution N(0, 1), by the
/// Box–Muller transform on two uniform draws of `rng`, with this module's
/// logarithm and cosine. (`rand_distr::Normal` calls `std`'s `exp` and
/// `ln`, which differ between targets.)
pub fn standard_normal<R: rand::Rng + ?Sized>(rng: &mut R) -> f64 {
    // u1 in (0, 1], so ln(u1) is finite.
    let u1 = 1.0 - rng.random::<f64>();
    let u2: f64 = rng.random();
    (-2.0 * ln(u1)).sqrt() * cos(std::f64::consts::TAU * u2)
}

/// Sorts `v` stably by `less` (a strict order: `less(a, b)` when `a` goes
/// before `b`): insertion sort of runs of 16, then bottom-up merges
/// through one buffer. With a total order the result is the one
/// `sort_by` gives (a stable sort's output is unique); it is here because
/// each `sort_by` instantiates the standard library's driftsort (≈ 8 kB of
/// the wasm module per element type and comparator) where this is one
/// small loop.
pub fn sort_stable_by<T: Copy>(v: &mut [T], less: impl Fn(&T, &T) -> bool) {
    const RUN: usize = 16;
    let n = v.len();
    for start in (0..n).step_by(RUN) {
        let end = (start + RUN).min(n);
        for i in start + 1..end {
            let x = v[i];
            let mut j = i;
            while j > start && less(&x, &v[j - 1]) {
                v[j] = v[j - 1];
                j -= 1;
            }
            v[j] = x;
        }
    }
    if n <= RUN {
        return;
    }
    let mut buf = v.to_vec();
    let mut width = RUN;
    let mut in_buf = false;
    while width < n {
        if in_buf {
            merge_pass(&buf, v, width, &less);
        } else {
            merge_pass(v, &mut buf, width, &less);
        }
        in_buf = !in_buf;
        width = width.saturating_mul(2);
    }
    if in_buf {
        v.copy_from_slice(&buf);
    }
}

/// One pass of [`sort_stable_by`]: merges the sorted runs of `width` of
/// `src` pairwise into `dst` (the left run first among equals).
fn merge_pass<T: Copy>(src: &[T], dst: &mut [T], width: usize, less: &impl Fn(&T, &T) -> bool) {
    let n = src.len();
    let mut start = 0;
    while start < n {
        let mid = start.saturating_add(width).min(n);
        let end = mid.saturating_add(width).min(n);
        let (mut i, mut j) = (start, mid);
        for slot in &mut dst[start..end] {
            if j < end && (i >= mid || less(&src[j], &src[i])) {
                *slot = src[j];
                j += 1;
            } else {
                *slot = src[i];
                i += 1;
            }
        }
        start = end;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::{FRAC_PI_2, PI};

    #[test]
    fn known_values() {
        assert_eq!(sin(0.0), 0.0);
        assert_eq!(cos(0.0), 1.0);
        assert_eq!(atan2(1.0, 0.0), FRAC_PI_2);
        assert_eq!(atan2(0.0, -1.0), PI);
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(ln(1.0), 0.0);
        assert_eq!(hypot(3.0, 4.0), 5.0);
        assert_eq!(hypot(3e300, 4e300), 5e300);
        assert_eq!(powf(2.0, 10.0), 1024.0);
        let v = rotate(FRAC_PI_2, Vector2::new(1.0, 0.0));
        assert!((v - Vector2::new(0.0, 1.0)).norm() < 1e-15);
        assert_eq!(angle(Vector2::new(-1.0, 0.0)), PI);
    }

    #[test]
    fn standard_normal_has_unit_moments() {
        use rand::SeedableRng;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let n = 100_000;
        let draws: Vec<f64> = (0..n).map(|_| standard_normal(&mut rng)).collect();
        let mean = draws.iter().sum::<f64>() / n as f64;
        let var = draws.iter().map(|x| (x - mean) * (x - mean)).sum::<f64>() / n as f64;
        assert!(mean.abs() < 0.01, "mean {mean}");
        assert!((var - 1.0).abs() < 0.02, "variance {var}");
        assert!(draws.iter().all(|x| x.is_finite()));
    }
    #[test]
    fn sort_stable_by_is_sort_by() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for n in [0, 1, 2, 15, 16, 17, 31, 33, 100, 1000, 4099] {
            // Few distinct keys, so that ties test the stability.
            let v: Vec<(u8, usize)> = (0..n).map(|i| (rng.random_range(0..8), i)).collect();
            let mut ours = v.clone();
            sort_stable_by(&mut ours, |a, b| a.0 < b.0);
            let mut std = v;
            std.sort_by_key(|a| a.0);
            assert_eq!(ours, std, "n = {n}");
        }
    }
}
