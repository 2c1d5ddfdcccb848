//! tanh over a whole vector at once, for the smooth Coulomb sign of the
//! eight winches.
//!
//! glibc's `tanh` branches on its argument, so each call runs alone, at
//! about 60 instructions. The plant evaluates it 24 times per 1 ms step
//! (8 winches, 3 right-hand sides) and the controller 8 times, which made it
//! 8 % of a closed-loop step. Here every lane runs the same straight-line
//! code: both branches of the classic algorithm are computed and one is
//! selected. The compiler then evaluates 2 (SSE2) or 4 (AVX2) lanes per
//! instruction.
//!
//! The algorithm is Cephes' `tanh` (S. L. Moshier, *Methods and Programs for
//! Mathematical Functions*, 1989), with its `exp` for large arguments:
//! - for |x| < 0.625, x + x^3 P(x^2) / Q(x^2) (a 2/3 rational function);
//! - otherwise 1 - 2 / (e^(2|x|) + 1), with the sign of x;
//! - e^y as 2^n e^r, r = y - n ln 2 in [-ln 2 / 2, ln 2 / 2], and
//!   e^r = 1 + 2 r P(r^2) / (Q(r^2) - r P(r^2)).
//!
//! Accuracy: within 2 ulp of a correctly rounded tanh over the whole
//! range (the tests compare with the system's `tanh` on a dense sweep).
//! It uses only +, -, *, / and bit operations, never a fused multiply-add,
//! so a build for any CPU level gives the same bits.

use nalgebra::SVector;

/// Above this |x|, tanh(x) rounds to +-1 (e^(-2x) < 2^-54 from about 18.7);
/// the argument is clamped there so that e^(2|x|) never overflows.
const SATURATION: f64 = 20.0;

/// Below this |x| the rational function, above it the exponential (Cephes).
const RATIONAL_LIMIT: f64 = 0.625;

/// tanh(x) for every entry: the same results as [`tanh`] entry by entry.
/// NaN stays NaN, +-infinity gives +-1.
#[inline]
pub fn tanh_vector<const N: usize>(x: &SVector<f64, N>) -> SVector<f64, N> {
    x.map(tanh)
}

/// tanh(x), branch-free (see the module docs).
#[inline(always)]
pub fn tanh(x: f64) -> f64 {
    // `y > SATURATION` is false for NaN, which then propagates.
    let y = x.abs();
    let y = if y > SATURATION { SATURATION } else { y };

    // |x| < 0.625: tanh y = y + y s P(s) / Q(s), s = y^2.
    let s = y * y;
    let p =
        (-9.643_991_794_250_523e-1 * s - 9.928_772_310_019_186e1) * s - 1.614_687_684_417_084_5e3;
    let q = ((s + 1.128_116_784_916_329_3e2) * s + 2.235_488_390_601_004_6e3) * s
        + 4.844_063_053_251_255e3;
    let small = y + y * s * (p / q);

    // |x| >= 0.625: 1 - 2 / (e^(2y) + 1).
    let large = 1.0 - 2.0 / (exp_moderate(2.0 * y) + 1.0);

    let magnitude = if y < RATIONAL_LIMIT { small } else { large };
    magnitude.copysign(x)
}

/// e^y for 0 <= y <= 2 [`SATURATION`] (and NaN), branch-free: Cephes' `exp`
/// without its range checks.
#[inline(always)]
fn exp_moderate(y: f64) -> f64 {
    const LOG2_E: f64 = std::f64::consts::LOG2_E;
    // ln 2 split so that n * LN2_HI is exact for |n| < 2^11 (Cody and Waite).
    const LN2_HI: f64 = 6.931_457_519_531_25e-1;
    const LN2_LO: f64 = 1.428_606_820_309_417_2e-6;
    // Adding 1.5 * 2^52 rounds a |v| < 2^51 to an integer, which then sits
    // in the low bits of the sum's mantissa: round and convert in two adds
    // and one integer subtraction, all of which vectorise (a float-to-int
    // conversion of 64-bit lanes does not before AVX-512).
    const ROUND: f64 = 6_755_399_441_055_744.0;
    let shifted = y * LOG2_E + ROUND;
    let n = shifted - ROUND;
    let r = (y - n * LN2_HI) - n * LN2_LO;
    let rr = r * r;
    let rp = r * ((1.261_771_930_748_106e-4 * rr + 3.029_944_077_074_419_6e-2) * rr + 1.0);
    let q = ((3.001_985_051_386_644_5e-6 * rr + 2.524_483_403_496_841e-3) * rr
        + 2.272_655_482_081_550_3e-1)
        * rr
        + 2.0;
    let e_r = 1.0 + 2.0 * (rp / (q - rp));
    // 2^n from the integer n in the low bits of `shifted` (0 <= n <= 58 here).
    let n_bits = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    let scale = f64::from_bits(n_bits.wrapping_add(1023) << 52);
    e_r * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in units in the last place between two finite doubles of
    /// the same sign.
    fn ulps(a: f64, b: f64) -> u64 {
        assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
        a.to_bits().abs_diff(b.to_bits())
    }

    /// The worst ulp distance to the system's tanh over `xs`.
    fn worst(xs: impl Iterator<Item = f64>) -> (u64, f64) {
        xs.map(|x| (ulps(tanh(x), x.tanh()), x))
            .max_by_key(|&(u, _)| u)
            .unwrap()
    }

    #[test]
    fn within_two_ulp_of_the_system_tanh_on_a_dense_sweep() {
        // Linear over [-25, 25], across both branches and the saturation.
        let (u, at) = worst((-1_000_000..=1_000_000).map(|k| k as f64 * 25e-6));
        assert!(u <= 2, "{u} ulp at {at}");
        // Around the branch point 0.625, densely.
        let (u, at) = worst((-100_000..=100_000).map(|k| 0.625 + k as f64 * 1e-9));
        assert!(u <= 2, "{u} ulp at {at}");
        // Logarithmic from 1e-300 to 1e2: tiny arguments keep full relative accuracy.
        let (u, at) = worst((0..=302_000).map(|k| 10f64.powf(-300.0 + k as f64 * 1e-3)));
        assert!(u <= 2, "{u} ulp at {at}");
        let (u, at) = worst((0..=302_000).map(|k| -(10f64.powf(-300.0 + k as f64 * 1e-3))));
        assert!(u <= 2, "{u} ulp at {at}");
    }

    #[test]
    fn exp_is_within_two_ulp_over_its_range() {
        for k in 0..=400_000 {
            let y = k as f64 * 1e-4;
            let (a, b) = (exp_moderate(y), y.exp());
            assert!(ulps(a, b) <= 2, "e^{y}: {a} vs {b}");
        }
    }

    #[test]
    fn special_values() {
        assert_eq!(tanh(0.0).to_bits(), 0.0f64.to_bits());
        assert_eq!(tanh(-0.0).to_bits(), (-0.0f64).to_bits());
        assert_eq!(tanh(f64::INFINITY), 1.0);
        assert_eq!(tanh(f64::NEG_INFINITY), -1.0);
        assert_eq!(tanh(1e300), 1.0);
        assert_eq!(tanh(-20.0), -1.0);
        assert_eq!(tanh(-19.0), (-19.0f64).tanh());
        assert!(tanh(f64::NAN).is_nan());
        assert!(tanh(-f64::NAN).is_nan());
        assert_eq!(tanh(f64::MIN_POSITIVE), f64::MIN_POSITIVE);
        assert_eq!(tanh(5e-324), 5e-324);
    }

    #[test]
    fn odd_and_monotone() {
        let mut previous = -1.0;
        for k in -400_000..=400_000 {
            let x = k as f64 * 5e-5;
            let t = tanh(x);
            assert_eq!(t, -tanh(-x), "not odd at {x}");
            assert!(t >= previous, "not monotone at {x}: {t} < {previous}");
            assert!(t.abs() <= 1.0);
            previous = t;
        }
    }

    #[test]
    fn vector_form_is_the_scalar_one_entry_by_entry() {
        let x = SVector::<f64, 8>::from_fn(|i, _| (i as f64 - 3.5) * 0.37);
        let t = tanh_vector(&x);
        for i in 0..8 {
            assert_eq!(t[i].to_bits(), tanh(x[i]).to_bits());
        }
    }
}
