//! tanh and x^p over a whole vector at once: the smooth Coulomb sign of the
//! eight winches and the controller's six fractional powers.
//!
//! glibc's `tanh` and `pow` branch on their argument, so each call runs
//! alone. The plant evaluates tanh 24 times per 1 ms step (8 winches, 3
//! right-hand sides), the controller 8 times, and the controller 6 powers.
//! Here every lane runs the same straight-line code: both branches of the
//! classic algorithm are computed and one is selected. The compiler then
//! evaluates 2 (SSE2) or 4 (AVX2) lanes per instruction.
//!
//! The algorithms are Cephes' (S. L. Moshier, *Methods and Programs for
//! Mathematical Functions*, 1989):
//! - tanh: for |x| < 0.625, x + x^3 P(x^2) / Q(x^2) (a 2/3 rational
//!   function); otherwise 1 - 2 / (e^(2|x|) + 1), with the sign of x;
//! - e^y as 2^n e^r, r = y - n ln 2 in [-ln 2 / 2, ln 2 / 2], and
//!   e^r = (Q(r^2) + r P(r^2)) / (Q(r^2) - r P(r^2)), kept as a fraction
//!   so that tanh's 2 / (e^(2|x|) + 1) takes one division, not two;
//! - ln x as e ln 2 + ln(1 + f), x = 2^e (1 + f), 1 + f in [1/sqrt 2, sqrt 2),
//!   ln(1 + f) = f - f^2/2 + f^3 P(f) / Q(f);
//! - x^p = e^(p ln x).
//!
//! Accuracy (the tests compare with the system's functions on dense
//! sweeps): tanh, e^y and ln x within 2 ulp; x^p within 3 + 2 |p ln x| ulp,
//! because the rounding of p ln x carries into the result (12 ulp for the
//! controller's |s|^0.33 at |s| = 1e-6). They use only +, -, *, / and bit
//! operations, never a fused multiply-add, so a build for any CPU level
//! gives the same bits.

use nalgebra::SVector;

/// Above this |x|, tanh(x) rounds to +-1 (e^(-2x) < 2^-54 from about 18.7);
/// the argument is clamped there so that e^(2|x|) never overflows.
const SATURATION: f64 = 20.0;

/// Below this |x| the rational function, above it the exponential (Cephes).
const RATIONAL_LIMIT: f64 = 0.625;

/// tanh(x) for every entry: the same results as [`tanh`] entry by entry.
/// NaN stays NaN, +-infinity gives +-1.
///
/// When every |x| is at least `SATURATION`, where tanh is +-1 to the last
/// bit (and [`tanh`] returns exactly that), the lanes are not computed: the
/// winches of a moving platform spin fast enough for their smooth Coulomb
/// signs to saturate together, most of the time.
#[inline]
pub fn tanh_vector<const N: usize>(x: &SVector<f64, N>) -> SVector<f64, N> {
    // One test over all lanes (no early exit); false for NaN.
    let saturated = x.iter().fold(true, |all, v| all & (v.abs() >= SATURATION));
    if saturated {
        x.map(|v| 1.0f64.copysign(v))
    } else {
        x.map(tanh)
    }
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

    // |x| >= 0.625: 1 - 2 / (e^(2y) + 1), with e^(2y) = num / den: one
    // division instead of two in a row.
    let [num, den] = exp_fraction(2.0 * y);
    let large = 1.0 - (2.0 * den) / (num + den);

    let magnitude = if y < RATIONAL_LIMIT { small } else { large };
    magnitude.copysign(x)
}

/// e^y for |y| <= 700 (and NaN), branch-free: Cephes' `exp` without its
/// range checks.
#[inline(always)]
fn exp_in_range(y: f64) -> f64 {
    let [num, den] = exp_fraction(y);
    num / den
}

/// e^y = num / den for |y| <= 700 (and NaN): Cephes' e^y = 2^n e^r with
/// r = y - n ln 2 in [-ln 2 / 2, ln 2 / 2] and e^r = 1 + 2 rp / (q - rp)
/// = (q + rp) / (q - rp), so num = 2^n (q + rp) and den = q - rp. tanh
/// needs 0 <= y <= 2 [`SATURATION`]. (Returning these two, not 2^n, rp
/// and q, keeps tanh vectorised over the eight winches.)
#[inline(always)]
fn exp_fraction(y: f64) -> [f64; 2] {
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
    // 2^n from the integer n in the low bits of `shifted` (|n| <= 1010 here;
    // a negative n wraps around and the shift drops the wrapped bits).
    let n_bits = shifted.to_bits().wrapping_sub(ROUND.to_bits());
    let scale = f64::from_bits(n_bits.wrapping_add(1023) << 52);
    [scale * (q + rp), q - rp]
}

/// x^p for every entry, for |p| <= 1 (the controller's exponents are in
/// (0, 1)): the same value as [`f64::powf`] to within a few ulp (see the
/// tests for the bound), computed as e^(p ln x) in vector registers when
/// every entry is in [1e-300, 1e300]; otherwise (0, subnormals, huge values,
/// infinities, NaN, negative numbers, |p| > 1) entry by entry with
/// [`f64::powf`]. In that range e^(p ln x) can neither overflow nor leave the
/// normal numbers.
#[inline]
pub fn powf_vector<const N: usize>(x: &SVector<f64, N>, p: f64) -> SVector<f64, N> {
    const LOW: f64 = 1e-300;
    const HIGH: f64 = 1e300;
    // One test over all lanes (no early exit), then one straight-line pass.
    let in_range = x
        .iter()
        .fold(p.abs() <= 1.0, |ok, v| ok & (LOW..=HIGH).contains(v));
    if in_range {
        x.map(|v| exp_in_range(p * ln_normal(v)))
    } else {
        x.map(|v| v.powf(p))
    }
}

/// ln x for a positive normal finite x, branch-free: Cephes' `log`
/// (x = 2^e m with m in [1/sqrt 2, sqrt 2), ln(1 + f) = f - f^2/2 + f^3 P(f)/Q(f)).
#[inline(always)]
fn ln_normal(x: f64) -> f64 {
    const MANTISSA: u64 = (1 << 52) - 1;
    const HALF_EXPONENT: u64 = 0x3fe0_0000_0000_0000;
    // 2^52 + k as a double has the integer k in its low mantissa bits:
    // the exponent field becomes a double without a 64-bit int conversion,
    // which does not vectorise before AVX-512.
    const TWO_52: f64 = 4_503_599_627_370_496.0;
    let bits = x.to_bits();
    // frexp: x = m 2^e with m in [1/2, 1).
    let m = f64::from_bits((bits & MANTISSA) | HALF_EXPONENT);
    let e = f64::from_bits(TWO_52.to_bits() | (bits >> 52)) - TWO_52 - 1022.0;
    let below = m < std::f64::consts::FRAC_1_SQRT_2;
    let e = if below { e - 1.0 } else { e };
    let f = if below { m + m - 1.0 } else { m - 1.0 };
    let z = f * f;
    let p = ((((1.018_756_638_045_809_3e-4 * f + 4.974_949_949_767_470_3e-1) * f
        + 4.705_791_198_788_817e0)
        * f
        + 1.449_892_253_416_109_3e1)
        * f
        + 1.793_686_785_078_198_2e1)
        * f
        + 7.708_387_337_558_854e0;
    let q = ((((f + 1.128_735_871_891_674_5e1) * f + 4.522_791_458_375_322e1) * f
        + 8.298_752_669_127_766e1)
        * f
        + 7.115_447_506_185_639e1)
        * f
        + 2.312_516_201_267_653_4e1;
    // ln 2 = 0.693359375 - 2.121944400546905827679e-4, the first part exact in e * it.
    let y = f * (z * (p / q)) - e * 2.121_944_400_546_905_8e-4 - 0.5 * z;
    (f + y) + e * 0.693_359_375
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
            let (a, b) = (exp_in_range(y), y.exp());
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
    fn the_saturated_shortcut_gives_the_lanes_own_values() {
        use nalgebra::SVector;
        // All lanes at or beyond SATURATION (the shortcut), and one lane
        // short of it (the full computation), against tanh lane by lane.
        let saturated = SVector::<f64, 8>::from_fn(|i, _| {
            let v = SATURATION * (1.0 + i as f64 * 0.37);
            if i % 3 == 0 {
                -v
            } else {
                v
            }
        });
        let mut mixed = saturated;
        mixed[5] = 0.3;
        let infinite = SVector::<f64, 8>::from_fn(|i, _| {
            if i % 2 == 0 {
                f64::INFINITY
            } else {
                f64::NEG_INFINITY
            }
        });
        for x in [saturated, mixed, infinite] {
            let lanes = x.map(tanh);
            let vector = tanh_vector(&x);
            for (a, b) in vector.iter().zip(lanes.iter()) {
                assert_eq!(a.to_bits(), b.to_bits(), "{x}");
            }
        }
        assert!(
            tanh_vector(&mixed)[5] < 0.3,
            "the mixed case takes the full path"
        );
        let mut with_nan = saturated;
        with_nan[2] = f64::NAN;
        assert!(tanh_vector(&with_nan)[2].is_nan());
        assert_eq!(tanh_vector(&with_nan)[0], -1.0);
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
    fn exp_is_within_two_ulp_on_negative_arguments() {
        for k in 0..=700_000 {
            let y = -(k as f64) * 1e-3;
            let (a, b) = (exp_in_range(y), y.exp());
            assert!(ulps(a, b) <= 2, "e^{y}: {a} vs {b}");
        }
    }

    #[test]
    fn ln_is_within_two_ulp_of_the_system_ln() {
        // Logarithmic sweep over [1e-300, 1e300], and densely around 1
        // (where ln x is small and the relative accuracy hardest).
        let wide = (0..=600_000).map(|k| 10f64.powf(-300.0 + k as f64 * 1e-3));
        let near_one = (-500_000..=500_000).map(|k| 1.0 + k as f64 * 1e-7);
        for x in wide.chain(near_one).filter(|&x| x != 1.0) {
            let (a, b) = (ln_normal(x), x.ln());
            assert!(ulps(a, b) <= 2, "ln {x}: {a} vs {b}");
        }
        assert_eq!(ln_normal(1.0), 0.0);
    }

    #[test]
    fn powf_is_within_a_few_ulp_of_the_system_powf() {
        // e^(p ln x) carries the rounding of p ln x into the result: about
        // |p ln x| to 2 |p ln x| ulp, plus 2 for ln and exp. The bound tested:
        // 3 + 2 |p ln x| (12 ulp for the controller's |s|^0.33 at |s| = 1e-6).
        let mut worst_excess = 0.0f64;
        for p in [0.33, 0.5, 0.9, 1.0, -0.5, 1e-3] {
            let xs = SVector::<f64, 6>::from_fn(|i, _| 1.3 + i as f64);
            for k in 0..=100_000 {
                let scale = 10f64.powf(-30.0 + k as f64 * 6e-4);
                let x = xs * scale;
                let got = powf_vector(&x, p);
                for i in 0..6 {
                    let want = x[i].powf(p);
                    let bound = 3.0 + 2.0 * (p * x[i].ln()).abs();
                    let u = ulps(got[i], want) as f64;
                    assert!(u <= bound, "{}^{p}: {} vs {want} ({u} ulp)", x[i], got[i]);
                    worst_excess = worst_excess.max(u / bound);
                }
            }
        }
        assert!(worst_excess > 0.0);
    }

    #[test]
    fn powf_outside_the_range_is_the_system_powf() {
        let p = 0.33;
        let cases = [
            [0.0, 1.0, 2.0, 3.0],
            [1e-310, 1.0, 2.0, 3.0],
            [f64::INFINITY, 1.0, 2.0, 3.0],
            [f64::NAN, 1.0, 2.0, 3.0],
            [-2.0, 1.0, 2.0, 3.0],
            [1e301, 1.0, 2.0, 3.0],
        ];
        for c in cases {
            let x = SVector::<f64, 4>::from(c);
            let got = powf_vector(&x, p);
            for i in 0..4 {
                let want = x[i].powf(p);
                assert!(
                    got[i].to_bits() == want.to_bits() || (got[i].is_nan() && want.is_nan()),
                    "{}^{p}: {} vs {want}",
                    x[i],
                    got[i]
                );
            }
        }
        // |p| > 1 also takes the system's powf.
        let x = SVector::<f64, 2>::new(2.0, 3.0);
        assert_eq!(powf_vector(&x, 1.5), x.map(|v| v.powf(1.5)));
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
