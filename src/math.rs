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
//! [`atan2`] and [`exp`], which every µNav step calls, run libm's own
//! operations inline for the arguments a simulation gives them (without
//! libm's special cases and calls) and call libm for the rest: the same
//! bits as libm's, which their tests check on special values, thresholds
//! and millions of random arguments.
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

/// The angle of the vector (x, y) (rad, in (−π, π]), as `y.atan2(x)`:
/// libm's `atan2`, to the last bit. Where both coordinates are normal
/// numbers, `x ≠ 1` and |y/x| is within 2^±64 (every angle µNav and the
/// motion model take) it runs libm's own operations on the same numbers
/// inline, without libm's special cases and its call to `atan` (their
/// tests, sign handling and frames were a third of the instructions);
/// every other input goes to `libm::atan2`. A test compares the two bit
/// for bit on special values and millions of random ones.
#[inline]
pub fn atan2(y: f64, x: f64) -> f64 {
    const PI: f64 = f64::from_bits(0x4009_21fb_5444_2d18);
    const PI_LO: f64 = f64::from_bits(0x3ca1_a626_3314_5c07);
    let (bx, by) = (x.to_bits(), y.to_bits());
    let ix = (bx >> 32) as u32 & 0x7fff_ffff;
    let iy = (by >> 32) as u32 & 0x7fff_ffff;
    // Normal (not zero, subnormal, infinite or NaN): the high word of |·|
    // in [0x0010_0000, 0x7fef_ffff], so the sums below do not overflow.
    let normal = |i: u32| i.wrapping_sub(0x0010_0000) < 0x7fe0_0000;
    if normal(ix)
        && normal(iy)
        && bx != 1.0_f64.to_bits()
        && ix + (64 << 20) >= iy
        && iy + (64 << 20) >= ix
    {
        // libm's path: z = atan(|y/x|), then the quadrant.
        let z = atan_of_nonnegative((y / x).abs());
        return match (by >> 63 != 0, bx >> 63 != 0) {
            (false, false) => z,
            (true, false) => -z,
            (false, true) => PI - (z - PI_LO),
            (true, true) => (z - PI_LO) - PI,
        };
    }
    libm::atan2(y, x)
}

/// libm's `atan` (FreeBSD's s_atan.c) of a finite `t` in [2^-66, 2^66]:
/// the same operations on the same numbers, without the tests for NaN,
/// large and subnormal arguments and the sign, which such a `t` never
/// takes (for [`atan2`]).
#[inline(always)]
fn atan_of_nonnegative(t: f64) -> f64 {
    const ATANHI: [f64; 4] = [
        f64::from_bits(0x3fdd_ac67_0561_bb4f),
        f64::from_bits(0x3fe9_21fb_5444_2d18),
        f64::from_bits(0x3fef_730b_d281_f69b),
        f64::from_bits(0x3ff9_21fb_5444_2d18),
    ];
    const ATANLO: [f64; 4] = [
        f64::from_bits(0x3c7a_2b7f_222f_65e2),
        f64::from_bits(0x3c81_a626_3314_5c07),
        f64::from_bits(0x3c70_0788_7af0_cbbd),
        f64::from_bits(0x3c91_a626_3314_5c07),
    ];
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
    let it = (t.to_bits() >> 32) as u32;
    let (x, id) = if it < 0x3fdc_0000 {
        // |t| < 0.4375.
        if it < 0x3e40_0000 {
            return t;
        }
        (t, None)
    } else if it < 0x3ff3_0000 {
        if it < 0x3fe6_0000 {
            ((2. * t - 1.) / (2. + t), Some(0))
        } else {
            ((t - 1.) / (t + 1.), Some(1))
        }
    } else if it < 0x4003_8000 {
        ((t - 1.5) / (1. + 1.5 * t), Some(2))
    } else {
        (-1. / t, Some(3))
    };
    let z = x * x;
    let w = z * z;
    let s1 = z * (AT[0] + w * (AT[2] + w * (AT[4] + w * (AT[6] + w * (AT[8] + w * AT[10])))));
    let s2 = w * (AT[1] + w * (AT[3] + w * (AT[5] + w * (AT[7] + w * AT[9]))));
    match id {
        None => x - x * (s1 + s2),
        Some(id) => ATANHI[id] - (x * (s1 + s2) - ATANLO[id] - x),
    }
}

/// eˣ: libm's `exp`, to the last bit. For |x| below 708.39 (libm's own
/// limit for its special cases) it runs libm's operations inline, with
/// the final scaling by 2^k (libm's `scalbn`, one multiplication by a
/// power of two for such k) as that one multiplication; larger |x| and
/// NaN go to `libm::exp`. Tested bit for bit against it.
#[inline]
pub fn exp(x: f64) -> f64 {
    const HALF: [f64; 2] = [0.5, -0.5];
    const LN2HI: f64 = f64::from_bits(0x3fe6_2e42_fee0_0000);
    const LN2LO: f64 = f64::from_bits(0x3dea_39ef_3579_3c76);
    const INVLN2: f64 = f64::from_bits(0x3ff7_1547_652b_82fe);
    const P1: f64 = f64::from_bits(0x3fc5_5555_5555_553e);
    const P2: f64 = f64::from_bits(0xbf66_c16c_16be_bd93);
    const P3: f64 = f64::from_bits(0x3f11_566a_af25_de2c);
    const P4: f64 = f64::from_bits(0xbebb_bd41_c5d2_6bf1);
    const P5: f64 = f64::from_bits(0x3e66_3769_72be_a4d0);
    let hx = (x.to_bits() >> 32) as u32 & 0x7fff_ffff;
    if hx >= 0x4086_232b {
        return libm::exp(x);
    }
    let sign = (x.to_bits() >> 63) as usize;
    let (hi, lo, k) = if hx > 0x3fd6_2e42 {
        // |x| > ln2/2.
        let k = if hx >= 0x3ff0_a2b2 {
            (INVLN2 * x + HALF[sign]) as i32
        } else {
            1 - sign as i32 - sign as i32
        };
        (x - k as f64 * LN2HI, k as f64 * LN2LO, k)
    } else if hx > 0x3e30_0000 {
        (x, 0., 0)
    } else {
        return 1. + x;
    };
    let x = if k == 0 { hi } else { hi - lo };
    let xx = x * x;
    let c = x - xx * (P1 + xx * (P2 + xx * (P3 + xx * (P4 + xx * P5))));
    let y = 1. + (x * c / (2. - c) - lo + hi);
    if k == 0 {
        y
    } else {
        // |k| ≤ 1022 here: 2^k is a normal number.
        y * f64::from_bits(((0x3ff + k) as u64) << 52)
    }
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

    /// Inputs for the bit-for-bit tests: special values, values at and
    /// around every threshold the inline paths test, and random ones
    /// (uniform bit patterns, so every exponent, subnormals, infinities
    /// and NaNs; and uniform over the ranges the simulation uses).
    fn test_values(thresholds: &[f64], scale: f64) -> Vec<f64> {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let mut v = vec![
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE,
            f64::MAX,
            f64::EPSILON,
            5e-324,
        ];
        for &t in thresholds {
            let b = t.to_bits();
            for d in 0..8u64 {
                for x in [f64::from_bits(b + d), f64::from_bits(b - d)] {
                    v.extend([x, -x]);
                }
            }
        }
        for _ in 0..100_000 {
            v.push(f64::from_bits(rng.random::<u64>()));
            v.push(scale * (2.0 * rng.random::<f64>() - 1.0));
            v.push((2.0 * rng.random::<f64>() - 1.0) * 1.5);
        }
        v
    }

    #[test]
    fn atan2_is_libms_to_the_last_bit() {
        use rand::{Rng, SeedableRng};
        // The thresholds of atan (0.4375, 0.6875, 1.1875, 2.4375, 2^-27,
        // 2^66), of the ratio (2^±64) and 1.
        let thresholds = [
            0.4375,
            0.6875,
            1.1875,
            2.4375,
            f64::from_bits(0x3e40_0000_0000_0000),
            f64::from_bits(0x4410_0000_0000_0000),
            f64::from_bits(0x43f0_0000_0000_0000),
            f64::from_bits(0x3bf0_0000_0000_0000),
            1.0,
        ];
        let values = test_values(&thresholds, 10.0);
        let same = |y: f64, x: f64| {
            let (ours, theirs) = (atan2(y, x), libm::atan2(y, x));
            assert!(
                ours.to_bits() == theirs.to_bits() || (ours.is_nan() && theirs.is_nan()),
                "atan2({y:e}, {x:e}) = {ours:e}, libm {theirs:e}"
            );
        };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(12);
        for (i, &y) in values.iter().enumerate() {
            same(y, values[(i * 7919 + 13) % values.len()]);
            same(y, values[rng.random_range(0..values.len())]);
            // y/x at the thresholds of atan.
            for &t in &thresholds {
                same(y, y / t);
                same(y * t, y);
            }
            // Unit vectors, as µNav's bearings.
            let a = std::f64::consts::PI * (2.0 * rng.random::<f64>() - 1.0);
            same(sin(a), cos(a));
        }
    }

    #[test]
    fn exp_is_libms_to_the_last_bit() {
        use std::f64::consts::LN_2;
        // The thresholds of exp: ln2/2, 3·ln2/2, 2^-28, 708.39…, 709.78…,
        // −745.13…, and multiples of ln2/2 (where k changes).
        let mut thresholds = vec![
            0.5 * LN_2,
            1.5 * LN_2,
            f64::from_bits(0x3e30_0000_0000_0000),
            708.396_418_532_264_1,
            709.782_712_893_384,
            745.133_219_101_941_1,
        ];
        thresholds.extend((1..2100).map(|k| f64::from(k) * 0.5 * LN_2));
        for x in test_values(&thresholds, 750.0) {
            let (ours, theirs) = (exp(x), libm::exp(x));
            assert!(
                ours.to_bits() == theirs.to_bits() || (ours.is_nan() && theirs.is_nan()),
                "exp({x:e}) = {ours:e}, libm {theirs:e}"
            );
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
