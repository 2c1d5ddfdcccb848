//! Imperfect sensors between the plant and the controller: encoder
//! quantisation, seeded measurement noise and a delay of whole
//! communication steps, each off by default.
//!
//! The sensors read 28 channels ([`Signals`]): the platform pose (6) and
//! pose rate (6), as a motion-capture system would, and the winch angles
//! (8) and speeds (8), as the motor encoders and drives would. The
//! measurement of sample `k` (the value the true signals hold at the k-th
//! communication point) is, per channel:
//!
//! - **noise**: `truth + sigma * z`, with `z` a standard normal drawn from
//!   the seeded generator [`normal`] for that sample and channel (so the
//!   same seed gives the same bits, and a sample's noise does not depend on
//!   the other channels or on how the run was split);
//! - **quantisation** (winch angles only): the noisy angle to a whole count
//!   of an encoder with `counts_per_revolution` counts, `Floor` (an
//!   incremental encoder reports the edges passed: error in \[0, 1) count,
//!   biased by half a count) or `Nearest` (error within half a count, no
//!   bias). Noise before quantisation, so the output is always a whole
//!   count, as an encoder's is.
//! - **speed**: the true winch speed plus its noise, not a difference
//!   quotient of the counts. A servo drive reports a filtered speed of its
//!   own; the difference of two counts over one 1 ms step would instead be
//!   a multiple of `2 pi / (N h)` (0.024 rad/s at 2^18 counts, 1 ms), a
//!   quantisation far coarser than the angle's and half a step late.
//! - **delay** of `d` steps: the output at communication point `n` is the
//!   measurement of sample `max(0, n - d)` (before `d` steps have passed,
//!   the first sample), held in a ring buffer.
//!
//! With every effect off the output is the input, bit for bit.

use serde::{Deserialize, Serialize};

use crate::robot::InvalidParameter;

/// Number of measured channels: pose, velocity, winch_angle, winch_speed.
pub const CHANNELS: usize = 28;
/// Index of the first pose channel (x, y, z \[m\], phi, theta, psi \[rad\]).
pub const POSE: usize = 0;
/// Index of the first pose-rate channel \[m/s, rad/s\].
pub const VELOCITY: usize = 6;
/// Index of the first winch angle channel q_i \[rad\].
pub const WINCH_ANGLE: usize = 12;
/// Index of the first winch speed channel q_dot_i \[rad/s\].
pub const WINCH_SPEED: usize = 20;
/// Longest delay accepted, in communication steps (the buffer is part of
/// the FMU state: 1000 steps are 224 kB).
pub const MAX_DELAY_STEPS: usize = 1000;

/// The 28 channels, in the order of the constants above.
pub type Signals = [f64; CHANNELS];

/// How a winch angle becomes a whole count.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Rounding {
    /// The count below: `floor(q / delta)` (code 0).
    Floor,
    /// The nearest count, ties away from zero (code 1).
    Nearest,
}

/// What the sensors do; the default does nothing.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SensorConfig {
    /// Encoder counts per drum revolution; 0 = no quantisation.
    pub counts_per_revolution: u32,
    /// Floor or nearest count.
    pub rounding: Rounding,
    /// Standard deviation of the noise of each channel (units of the channel); 0 = none.
    pub noise_std: Signals,
    /// Seed of the noise generator.
    pub seed: u64,
    /// Delay in communication steps, at most [`MAX_DELAY_STEPS`].
    pub delay_steps: usize,
}

impl Default for SensorConfig {
    fn default() -> Self {
        SensorConfig {
            counts_per_revolution: 0,
            rounding: Rounding::Floor,
            noise_std: [0.0; CHANNELS],
            seed: 0,
            delay_steps: 0,
        }
    }
}

impl SensorConfig {
    /// Refuses a negative or non-finite noise level and a delay beyond
    /// [`MAX_DELAY_STEPS`]; `name(channel)` names a channel's noise parameter.
    pub fn validate(&self, name: impl Fn(usize) -> String) -> Result<(), InvalidParameter> {
        for (c, s) in self.noise_std.iter().enumerate() {
            if !(s.is_finite() && *s >= 0.0) {
                return Err(InvalidParameter::new(
                    name(c),
                    *s,
                    "must be finite and >= 0",
                ));
            }
        }
        if self.delay_steps > MAX_DELAY_STEPS {
            return Err(InvalidParameter::new(
                "delay_steps",
                self.delay_steps as f64,
                "must be in [0, 1000]",
            ));
        }
        Ok(())
    }

    /// The encoder's count in rad, `None` without quantisation.
    pub fn count_angle(&self) -> Option<f64> {
        (self.counts_per_revolution > 0)
            .then(|| std::f64::consts::TAU / f64::from(self.counts_per_revolution))
    }
}

/// The sensors: their configuration, the delay buffer and the sample count.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensors {
    config: SensorConfig,
    /// The last `min(delay, samples)` measurements, oldest at `head` once full.
    buffer: Vec<Signals>,
    head: usize,
    /// Index of the current sample: the number of steps taken.
    sample: u64,
}

impl Sensors {
    /// Sensors with a checked configuration (see [`SensorConfig::validate`]).
    pub fn new(
        config: SensorConfig,
        name: impl Fn(usize) -> String,
    ) -> Result<Sensors, InvalidParameter> {
        config.validate(name)?;
        Ok(Sensors {
            buffer: Vec::with_capacity(config.delay_steps),
            config,
            head: 0,
            sample: 0,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &SensorConfig {
        &self.config
    }

    /// The index of the current sample (steps taken since the start).
    pub fn sample_index(&self) -> u64 {
        self.sample
    }

    /// The measurement of `truth` as sample `k`: noise, then quantisation
    /// of the winch angles. The identity when both are off.
    pub fn measure(&self, truth: &Signals, k: u64) -> Signals {
        let mut out = *truth;
        for (c, (y, s)) in out.iter_mut().zip(&self.config.noise_std).enumerate() {
            if *s > 0.0 {
                *y += s * normal(self.config.seed, k, c);
            }
        }
        if let Some(delta) = self.config.count_angle() {
            for q in &mut out[WINCH_ANGLE..WINCH_SPEED] {
                *q = quantise(*q, delta, self.config.rounding);
            }
        }
        out
    }

    /// The output now, with the true signals `truth` of the current sample:
    /// its measurement without delay, else the one of `d` samples ago (the
    /// first sample's until `d` steps have passed).
    pub fn output(&self, truth: &Signals) -> Signals {
        match self.buffer.get(self.head) {
            Some(old) => *old,
            None => self.measure(truth, self.sample),
        }
    }

    /// The step from the current sample (true signals `truth`, held over the
    /// step) to the next: stores its measurement when delaying.
    pub fn advance(&mut self, truth: &Signals) {
        let d = self.config.delay_steps;
        if d > 0 {
            let m = self.measure(truth, self.sample);
            if self.buffer.len() < d {
                self.buffer.push(m);
            } else {
                self.buffer[self.head] = m;
                self.head = (self.head + 1) % d;
            }
        }
        self.sample += 1;
    }
}

/// `q` to a whole number of counts of `delta` rad.
pub fn quantise(q: f64, delta: f64, rounding: Rounding) -> f64 {
    let n = match rounding {
        Rounding::Floor => (q / delta).floor(),
        Rounding::Nearest => (q / delta).round(),
    };
    n * delta
}

/// SplitMix64's increment (Steele, Lea, Flood 2014; the golden ratio times 2^64).
pub const SPLITMIX_GAMMA: u64 = 0x9e37_79b9_7f4a_7c15;

/// SplitMix64's output function.
pub fn splitmix64_mix(z: u64) -> u64 {
    let z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    let z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// The n-th output (n >= 1) of SplitMix64 seeded with `seed`:
/// `mix(seed + n * gamma)`, random access into the sequence.
pub fn splitmix64_nth(seed: u64, n: u64) -> u64 {
    splitmix64_mix(seed.wrapping_add(n.wrapping_mul(SPLITMIX_GAMMA)))
}

/// The standard normal of sample `k`, channel `c`: Box-Muller
/// `sqrt(-2 ln u1) cos(2 pi u2)` on outputs `2 (28 k + c) + 1` and `+ 2` of
/// SplitMix64 from `seed`, as u1 in (0, 1] and u2 in \[0, 1) (53 bits each).
/// Deterministic; the bits depend on the platform's `ln` and `cos` only.
pub fn normal(seed: u64, k: u64, c: usize) -> f64 {
    let n = k
        .wrapping_mul(CHANNELS as u64)
        .wrapping_add(c as u64)
        .wrapping_mul(2)
        .wrapping_add(1);
    let scale = 1.0 / (1u64 << 53) as f64;
    let u1 = ((splitmix64_nth(seed, n) >> 11) + 1) as f64 * scale;
    let u2 = (splitmix64_nth(seed, n + 1) >> 11) as f64 * scale;
    (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
}
