//! The one implementation of every transcendental function the crate uses,
//! on every target: the [`libm`] crate (a Rust port of musl's libm), except
//! [`exp`] and [`atan`], which are the crate's own with libm's accuracy and
//! less latency (µNav's step waits on them; their docs say how).
//!
//! `f64::sin`, `atan2`, `exp`, `ln`, `hypot`… call the platform's C
//! library on a native build (glibc on Linux, whose results may differ from
//! another's in the last bit) and a Rust port of musl on
//! `wasm32-unknown-unknown`. A last-bit difference that feeds a threshold
//! (µNav's switch to boundary following) makes the same scenario run
//! differently in the CLI and in the page. Routing every call through
//! this module (libm, or arithmetic alone) makes a native run and a wasm
//! run equal to the last bit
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

/// atan x (rad, in [−π/2, π/2]).
///
/// libm's (FreeBSD's `s_atan.c`: the same reduction to |x| < 7/16 by
/// atan(x) = atan(c) + atan((x − c)/(1 + c·x)) for c in {½, 1, 3/2, ∞}, the
/// same coefficients), with its polynomial in x² evaluated in Estrin's
/// scheme instead of two interleaved Horner chains: about a dozen cycles
/// less latency, on the path of µNav's bearing filter (see [`exp`]). Error
/// within 1 ulp of libm's on every argument the tests draw; the same bits
/// on every target.
#[inline]
pub fn atan(x: f64) -> f64 {
    /// atan(½), atan(1), atan(3/2), atan(∞) in two parts each (fdlibm's).
    const HI: [f64; 4] = [
        f64::from_bits(0x3fdd_ac67_0561_bb4f),
        f64::from_bits(0x3fe9_21fb_5444_2d18),
        f64::from_bits(0x3fef_730b_d281_f69b),
        f64::from_bits(0x3ff9_21fb_5444_2d18),
    ];
    const LO: [f64; 4] = [
        f64::from_bits(0x3c7a_2b7f_222f_65e2),
        f64::from_bits(0x3c81_a626_3314_5c07),
        f64::from_bits(0x3c70_0788_7af0_cbbd),
        f64::from_bits(0x3c91_a626_3314_5c07),
    ];
    /// fdlibm's minimax coefficients of (atan t − t)/t³ ≈ −Σ AT[i]·t²ⁱ.
    const AT: [f64; 11] = [
        f64::from_bits(0x3fd5_5555_5555_550d),
        f64::from_bits(0xbfc9_9999_9998_ebc4),
        f64::from_bits(0x3fc2_4924_9200_83ff),
        f64::from_bits(0xbfbc_71c6_fe23_1671),
        f64::from_bits(0x3fb7_45cd_c54c_206e),
        f64::from_bits(0xbfb3_b0f2_af74_9a6d),
        f64::from_bits(0x3fb1_0d66_a0d0_3d51),
        f64::from_bits(0xbfad_de2d_52de_fd9a),
        f64::from_bits(0x3fa9_7b4b_2476_0deb),
        f64::from_bits(0xbfa2_b444_2c6a_6c2f),
        f64::from_bits(0x3f90_ad3a_e322_da11),
    ];
    let a = x.abs();
    // |x| < 2⁻²⁷: atan x rounds to x (and NaN is NaN); |x| ≥ 2⁶⁶ to ±π/2.
    if a < f64::from_bits(0x3e40_0000_0000_0000) || a.is_nan() {
        return x;
    }
    if a >= f64::from_bits(0x4410_0000_0000_0000) {
        return if x < 0.0 { -HI[3] } else { HI[3] };
    }
    let (t, id) = if a < 0.4375 {
        (x, None)
    } else if a < 0.6875 {
        ((2.0 * a - 1.0) / (2.0 + a), Some(0))
    } else if a < 1.1875 {
        ((a - 1.0) / (a + 1.0), Some(1))
    } else if a < 2.4375 {
        ((a - 1.5) / (1.0 + 1.5 * a), Some(2))
    } else {
        (-1.0 / a, Some(3))
    };
    let z = t * t;
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    let p = ((AT[0] + z * AT[1]) + z2 * (AT[2] + z * AT[3]))
        + z4 * ((AT[4] + z * AT[5]) + z2 * (AT[6] + z * AT[7]))
        + z8 * ((AT[8] + z * AT[9]) + z2 * AT[10]);
    let s = z * p;
    match id {
        None => t - t * s,
        Some(i) => {
            let r = HI[i] - ((t * s - LO[i]) - t);
            if x < 0.0 { -r } else { r }
        }
    }
}

/// The angle of the vector (x, y) (rad, in (−π, π]), as `y.atan2(x)`.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// eˣ.
///
/// The crate's own, not libm's, for its latency: µNav's step evaluates two
/// exponentials (Rule 3's F, then the weight Wf) one after the other on
/// the path from a reading to the command, so their latency is part of
/// the step's time (docs/PERFORMANCE.md). libm's (FreeBSD's `e_exp.c`)
/// ends its polynomial with a division and a call to `scalbn`; this one
/// reduces x = k·ln 2 + r (|r| ≤ ln 2 / 2, with fdlibm's two-part ln 2),
/// evaluates eʳ as 1 + (r + r²·Q(r)), Q the Taylor polynomial of
/// (eʳ − 1 − r)/r² to degree 11 in Estrin's scheme (independent products
/// rather than one chain of them), and scales by 2ᵏ made from its bits.
/// Within 1 ulp of libm's on every argument the tests draw (and of
/// glibc's, on 5 million: each differs from glibc in the last bit on about
/// a tenth of them). Plain IEEE 754 arithmetic, so the same bits on every
/// target. ∞ past ln(f64::MAX), 0 below the least subnormal, NaN for NaN.
#[inline]
pub fn exp(x: f64) -> f64 {
    if x.abs() > 708.0 || x.is_nan() {
        return exp_outside(x);
    }
    // |k| ≤ 1022 here: 2ᵏ is normal, and so is p·2ᵏ (p in [0.7, 1.42]).
    let (p, k) = exp_parts(x);
    p * two_to(k)
}

/// [`exp`] for NaN and |x| > 708, where 2ᵏ alone would leave the normal
/// range: the scaling in two exact halves, so that a subnormal result is
/// rounded once.
#[cold]
#[inline(never)]
fn exp_outside(x: f64) -> f64 {
    /// ln(f64::MAX) and the argument whose eˣ rounds to the least
    /// subnormal's half (libm's and fdlibm's bounds).
    const OVERFLOW: f64 = 709.782_712_893_384;
    const UNDERFLOW: f64 = -745.133_219_101_941_1;
    if x.is_nan() {
        return x;
    }
    if x > OVERFLOW {
        return f64::INFINITY;
    }
    if x < UNDERFLOW {
        return 0.0;
    }
    let (p, k) = exp_parts(x);
    let half = k / 2;
    p * two_to(half) * two_to(k - half)
}

/// 2ᵏ for an exponent k of a normal double (−1022 ≤ k ≤ 1023).
#[inline]
fn two_to(k: i64) -> f64 {
    f64::from_bits(((k + 1023) as u64) << 52)
}

/// eˣ = p·2ᵏ for |x| ≤ 746 (see [`exp`]).
#[inline]
fn exp_parts(x: f64) -> (f64, i64) {
    /// 1.5·2⁵²: adding it rounds to an integer (ties to even).
    const ROUND: f64 = 6_755_399_441_055_744.0;
    /// ln 2 in two parts, the high one with 32 trailing zero bits, so that
    /// k·LN2_HI is exact for every k here (fdlibm's).
    const LN2_HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2_LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    /// 1/n! for n = 2..13.
    const C: [f64; 12] = [
        1.0 / 2.0,
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 120.0,
        1.0 / 720.0,
        1.0 / 5_040.0,
        1.0 / 40_320.0,
        1.0 / 362_880.0,
        1.0 / 3_628_800.0,
        1.0 / 39_916_800.0,
        1.0 / 479_001_600.0,
        1.0 / 6_227_020_800.0,
    ];
    let kf = (x * std::f64::consts::LOG2_E + ROUND) - ROUND;
    let r = (x - kf * LN2_HI) - kf * LN2_LO;
    let r2 = r * r;
    let r4 = r2 * r2;
    let r8 = r4 * r4;
    let q = ((C[0] + r * C[1]) + r2 * (C[2] + r * C[3]))
        + r4 * ((C[4] + r * C[5]) + r2 * (C[6] + r * C[7]))
        + r8 * ((C[8] + r * C[9]) + r2 * (C[10] + r * C[11]));
    (1.0 + (r + r2 * q), kf as i64)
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

    /// The distance in units in the last place between two finite
    /// doubles of one sign.
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64).abs_diff(b.to_bits() as i64)
    }

    /// Fails unless `ours` (of function `name` at `x`) is libm's `theirs`
    /// or within 1 ulp of it; returns whether the bits differ.
    fn assert_within_one_ulp(name: &str, x: f64, ours: f64, theirs: f64) -> bool {
        assert!(
            ours == theirs || ulps(ours, theirs) <= 1,
            "{name}({x:e}): {ours:e} vs libm {theirs:e}"
        );
        ours.to_bits() != theirs.to_bits()
    }

    #[test]
    fn exp_is_within_one_ulp_of_libms() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut off = 0u32;
        let n = 400_000;
        for i in 0..n {
            // Every scale: the whole range, µNav's arguments (|x| < 60),
            // small ones, the reduction's boundaries k·ln 2 / 2.
            let x = match i % 4 {
                0 => rng.random_range(-708.0..=708.0),
                1 => rng.random_range(-60.0..60.0),
                2 => rng.random_range(-1.0..1.0) * powf(10.0, -f64::from(rng.random_range(0..20))),
                _ => {
                    let k = f64::from(rng.random_range(-2000..2000));
                    k * std::f64::consts::LN_2 / 2.0 + rng.random_range(-1e-12..1e-12)
                }
            };
            off += u32::from(assert_within_one_ulp("exp", x, exp(x), libm::exp(x)));
        }
        // Mostly the same bits: a difference is a last-bit rounding.
        assert!(off < n / 20, "{off} of {n} differ");
        // Past |x| = 708: 2ᵏ in two halves, subnormal results.
        for _ in 0..100_000 {
            let x = rng.random_range(-745.1..709.78);
            assert_within_one_ulp("exp", x, exp(x), libm::exp(x));
        }
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            708.0,
            -708.0,
            709.5,
            709.78,
            709.8,
            -720.0,
            -745.0,
            -745.2,
            -745.5,
            1e-300,
            -1e-300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
            f64::MIN,
        ] {
            assert_within_one_ulp("exp", x, exp(x), libm::exp(x));
        }
        assert!(exp(f64::NAN).is_nan());
        // Increasing, as F's dominance tests assume (µNav's Rule 3).
        let mut prev = exp(-5.0);
        for i in 1..200_000 {
            let e = exp(-5.0 + f64::from(i) * 5e-5);
            assert!(e >= prev);
            prev = e;
        }
    }

    #[test]
    fn atan_is_within_one_ulp_of_libms() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
        let mut off = 0u32;
        let n = 400_000;
        for i in 0..n {
            // Every reduction interval and its boundaries, tiny and huge.
            let x: f64 = match i % 4 {
                0 => rng.random_range(-3.0..3.0),
                1 => rng.random_range(-1.0..1.0) * powf(10.0, f64::from(rng.random_range(-30..30))),
                2 => {
                    let edge = [0.4375, 0.6875, 1.1875, 2.4375][rng.random_range(0..4)];
                    edge * (1.0 + rng.random_range(-1e-9..1e-9))
                }
                _ => rng.random_range(-0.05..0.05),
            };
            off += u32::from(assert_within_one_ulp("atan", x, atan(x), libm::atan(x)));
        }
        assert!(off < n / 20, "{off} of {n} differ");
        for x in [
            0.0,
            -0.0,
            1e-300,
            -1e-9,
            0.4375,
            1.0,
            -1.0,
            1e20,
            -1e20,
            1e300,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::MAX,
        ] {
            assert!(ulps(atan(x), libm::atan(x)) <= 1, "atan({x:e})");
        }
        assert!(atan(f64::NAN).is_nan());
        assert_eq!(atan(-0.0).to_bits(), (-0.0f64).to_bits());
        // Odd to the last bit, as µNav's `atan2` helper relies on.
        for _ in 0..10_000 {
            let x: f64 = rng.random_range(-10.0..10.0);
            assert_eq!(atan(-x).to_bits(), (-atan(x)).to_bits(), "atan(−{x:e})");
        }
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
