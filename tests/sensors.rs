//! The imperfect sensors (cogiro::sensors) against what they model: the
//! quantisation error of an encoder, the statistics of Gaussian noise, an
//! exact shift by the delay, and the identity when everything is off.

use cogiro::sensors::{
    normal, quantise, Rounding, SensorConfig, Sensors, Signals, CHANNELS, WINCH_ANGLE, WINCH_SPEED,
};
use std::f64::consts::TAU;

fn sensors(config: SensorConfig) -> Sensors {
    Sensors::new(config, |c| format!("noise[{c}]")).unwrap()
}

/// A spread of values per channel and sample, including signed zeros,
/// subnormals and large values (the identity must keep every bit).
fn truth(k: u64) -> Signals {
    std::array::from_fn(|c| match (k as usize + c) % 7 {
        0 => -0.0,
        1 => f64::MIN_POSITIVE / 3.0,
        2 => 1e300,
        _ => ((k as f64) * 0.37 + c as f64).sin() * 10f64.powi(c as i32 % 5 - 2),
    })
}

#[test]
fn everything_off_is_the_identity_bit_for_bit() {
    let mut s = sensors(SensorConfig {
        seed: 12345, // a seed alone changes nothing
        ..SensorConfig::default()
    });
    for k in 0..500 {
        let x = truth(k);
        let y = s.output(&x);
        assert!(
            x.iter().zip(&y).all(|(a, b)| a.to_bits() == b.to_bits()),
            "sample {k}"
        );
        s.advance(&x);
    }
}

/// The encoder's angle over a sweep of 200000 angles across 40 rad (a cable
/// of a few tens of metres on the drum) at 2^18 and at 1000 counts per revolution.
#[test]
fn quantisation_error_within_a_count_and_its_mean() {
    for counts in [1u32 << 18, 1000] {
        let delta = TAU / f64::from(counts);
        let n = 200_000;
        for rounding in [Rounding::Floor, Rounding::Nearest] {
            let mut sum = 0.0;
            for i in 0..n {
                // Irrational step: the sweep does not lock on the count grid.
                let q = -20.0 + 40.0 * ((i as f64) * 0.618_033_988_749_895).fract();
                let m = quantise(q, delta, rounding);
                // A whole number of counts.
                let count = m / delta;
                assert!((count - count.round()).abs() < 1e-6, "{q}: {count} counts");
                let e = q - m; // true minus measured
                match rounding {
                    Rounding::Floor => assert!(e >= -1e-12 * q.abs() && e < delta, "{q}: {e}"),
                    Rounding::Nearest => assert!(e.abs() <= 0.5 * delta * (1.0 + 1e-9), "{q}: {e}"),
                }
                sum += e;
            }
            let mean = sum / n as f64;
            // A uniform error over one count: the mean is half a count for
            // floor and zero for nearest, give or take delta / sqrt(12 n) * 5.
            let expected = match rounding {
                Rounding::Floor => 0.5 * delta,
                Rounding::Nearest => 0.0,
            };
            let bound = 5.0 * delta / (12.0 * n as f64).sqrt();
            assert!(
                (mean - expected).abs() < bound,
                "{counts} counts, {rounding:?}: mean error {mean}, expected {expected} +- {bound}"
            );
        }
    }
}

/// Moderate values: a metre or a few tens of radians.
fn moderate(k: u64) -> Signals {
    std::array::from_fn(|c| 30.0 * ((k as f64) * 0.37 + c as f64).sin())
}

#[test]
fn only_the_winch_angles_are_quantised() {
    let delta = TAU / 1000.0;
    let s = sensors(SensorConfig {
        counts_per_revolution: 1000,
        ..SensorConfig::default()
    });
    let x = moderate(3);
    let y = s.measure(&x, 0);
    for c in 0..CHANNELS {
        if (WINCH_ANGLE..WINCH_SPEED).contains(&c) {
            let e = x[c] - y[c];
            assert!((0.0..delta).contains(&e), "channel {c}: error {e}");
            assert_ne!(x[c], y[c], "channel {c}");
        } else {
            assert_eq!(x[c].to_bits(), y[c].to_bits(), "channel {c}");
        }
    }
}

/// SplitMix64 as Steele, Lea and Flood publish it (a state advanced by the
/// golden gamma, then mixed), sequentially: the generator's random access
/// must be that sequence.
struct SplitMix64(u64);
impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}

#[test]
fn the_noise_is_splitmix64_through_box_muller() {
    let seed = 0xdead_beef;
    let mut g = SplitMix64(seed);
    for k in 0..50u64 {
        for c in 0..CHANNELS {
            let (a, b) = (g.next(), g.next());
            let u1 = ((a >> 11) + 1) as f64 / 2f64.powi(53);
            let u2 = (b >> 11) as f64 / 2f64.powi(53);
            let z = (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos();
            assert_eq!(
                normal(seed, k, c).to_bits(),
                z.to_bits(),
                "sample {k} channel {c}"
            );
        }
    }
}

#[test]
fn noise_statistics_and_reproducibility() {
    let sigma = 3e-4;
    let config = SensorConfig {
        noise_std: [sigma; CHANNELS],
        seed: 7,
        ..SensorConfig::default()
    };
    let mut s = sensors(config.clone());
    let mut again = sensors(config.clone());
    let mut other = sensors(SensorConfig { seed: 8, ..config });
    let n = 40_000;
    let x = moderate(1);
    let (mut sum, mut sum2) = ([0.0; CHANNELS], [0.0; CHANNELS]);
    let mut cross = 0.0; // channels 0 and 1, for their correlation
    let mut lag = 0.0; // channel 0 with itself one sample later
    let mut previous = 0.0;
    let mut differs = 0;
    for k in 0..n {
        let y = s.output(&x);
        let z = again.output(&x);
        assert!(
            y.iter().zip(&z).all(|(a, b)| a.to_bits() == b.to_bits()),
            "same seed, sample {k}"
        );
        differs += usize::from(other.output(&x)[0] != y[0]);
        let e: Vec<f64> = y.iter().zip(&x).map(|(a, b)| a - b).collect();
        for c in 0..CHANNELS {
            sum[c] += e[c];
            sum2[c] += e[c] * e[c];
        }
        cross += e[0] * e[1];
        lag += e[0] * previous;
        previous = e[0];
        s.advance(&x);
        again.advance(&x);
        other.advance(&x);
    }
    assert_eq!(differs, n, "another seed gives other noise");
    let nf = n as f64;
    for c in 0..CHANNELS {
        let mean = sum[c] / nf;
        let std = (sum2[c] / nf - mean * mean).sqrt();
        // 5 standard errors: sigma / sqrt(n) for the mean, sigma / sqrt(2 n) for the deviation.
        assert!(
            mean.abs() < 5.0 * sigma / nf.sqrt(),
            "channel {c}: mean {mean}"
        );
        assert!(
            (std - sigma).abs() < 5.0 * sigma / (2.0 * nf).sqrt(),
            "channel {c}: std {std}"
        );
    }
    for (what, r) in [("between channels", cross), ("between samples", lag)] {
        let corr = r / nf / (sigma * sigma);
        assert!(corr.abs() < 5.0 / nf.sqrt(), "correlation {what}: {corr}");
    }
}

#[test]
fn the_delay_shifts_the_measurement_by_exactly_k_steps() {
    for delay in [1usize, 2, 5] {
        let base = SensorConfig {
            counts_per_revolution: 1 << 18,
            noise_std: [1e-3; CHANNELS],
            seed: 99,
            ..SensorConfig::default()
        };
        let mut now = sensors(base.clone());
        let mut late = sensors(SensorConfig {
            delay_steps: delay,
            ..base
        });
        let mut history: Vec<Signals> = Vec::new();
        for n in 0..60u64 {
            let x = moderate(n);
            history.push(now.output(&x));
            let y = late.output(&x);
            let expected = history[(n as usize).saturating_sub(delay)];
            assert!(
                y.iter()
                    .zip(&expected)
                    .all(|(a, b)| a.to_bits() == b.to_bits()),
                "delay {delay}, step {n}"
            );
            now.advance(&x);
            late.advance(&x);
        }
    }
}

#[test]
fn bad_configurations_are_refused_by_name() {
    let mut noise = [0.0; CHANNELS];
    noise[13] = -1.0;
    let e = Sensors::new(
        SensorConfig {
            noise_std: noise,
            ..SensorConfig::default()
        },
        |c| format!("n{c}"),
    )
    .unwrap_err();
    assert_eq!(e.name, "n13");
    noise[13] = f64::NAN;
    assert!(Sensors::new(
        SensorConfig {
            noise_std: noise,
            ..SensorConfig::default()
        },
        |c| { format!("n{c}") }
    )
    .is_err());
    let e = Sensors::new(
        SensorConfig {
            delay_steps: 1001,
            ..SensorConfig::default()
        },
        |c| format!("n{c}"),
    )
    .unwrap_err();
    assert_eq!(e.name, "delay_steps");
}
