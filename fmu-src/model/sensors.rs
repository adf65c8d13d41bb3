//! What the vehicle's sensors report (INTERFACE.md, "Uncertainty"): the true state plus an error per state that is
//! white Gaussian noise and a random-walk bias, by group (position, attitude, velocity, rate), drawn once per
//! 0.1 s controller tick so that the measurement does not depend on a master's step size. The controller side
//! (autopilots, line-of-sight targets, observations) reads the measurement; the scoring outputs stay the truth.

use super::dynamics::State;
use super::gnc::ssa;
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;

/// The four groups of the state, three states each, in the state's order: `x y z`, `phi theta psi`,
/// `u_r v_r w_r`, `p q r`.
pub const GROUPS: [&str; 4] = ["position", "attitude", "velocity", "rate"];

/// The groups' units.
const UNITS: [&str; 4] = ["m", "rad", "m/s", "rad/s"];

/// The largest noise standard deviation per group. Beyond these a measurement says nothing about the state, and
/// the draws soon stop being finite numbers (1e308 made the outputs NaN at t = 0): a position fix 1 km off (the
/// line of sight looks 3 m ahead, the suites' paths span under a kilometre), an angle off by half a turn (`ssa`
/// wraps anything larger), a velocity off by 10 m/s (five times the vehicle's top speed) and a rate off by a turn
/// per second (the vehicle turns a few degrees per second).
pub const MAX_NOISE: [f64; 4] = [1e3, std::f64::consts::PI, 10.0, std::f64::consts::TAU];

/// The largest random-walk bias intensity per group, per square root of a second: the same numbers as
/// [`MAX_NOISE`], so that the largest bias spreads as far as the largest noise within its first second, already
/// no slow drift but a measurement lost.
pub const MAX_BIAS: [f64; 4] = MAX_NOISE;

/// The sensors' settings: per group the noise's standard deviation (m, rad, m/s, rad/s) and the bias's random-walk
/// intensity (the same unit per square root of a second), and the seed of their stream.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SensorConfig {
    pub noise: [f64; 4],
    pub bias: [f64; 4],
    pub seed: u64,
}

impl SensorConfig {
    /// No noise and no bias: the measurement is the truth, bit for bit, and no number is drawn.
    pub fn exact(&self) -> bool {
        self.noise.iter().chain(&self.bias).all(|v| *v == 0.0)
    }

    /// Every intensity finite, >= 0 and at most its group's bound ([`MAX_NOISE`], [`MAX_BIAS`]).
    pub fn validate(&self) -> Result<(), String> {
        for (kind, values, bounds, per) in [
            ("noise", &self.noise, &MAX_NOISE, ""),
            ("bias", &self.bias, &MAX_BIAS, "/sqrt(s)"),
        ] {
            for ((group, v), (most, unit)) in
                GROUPS.iter().zip(values).zip(bounds.iter().zip(UNITS))
            {
                if !(v.is_finite() && *v >= 0.0) {
                    return Err(format!(
                        "sensor.{kind}.{group} must be >= 0 and finite, got {v}"
                    ));
                }
                if v > most {
                    return Err(format!(
                        "sensor.{kind}.{group} = {v:?} refused: above its bound {most:?} {unit}{per} (the largest \
                         {kind} intensity of the {group} group, INTERFACE.md \"Uncertainty\")"
                    ));
                }
            }
        }
        Ok(())
    }
}

/// The sensors' state: the stream, the bias of each state and the error in effect until the next tick.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sensors {
    config: SensorConfig,
    rng: Xoshiro256PlusPlus,
    bias: [f64; 12],
    error: [f64; 12],
}

impl Sensors {
    /// The sensors at the first tick: bias zero, the first noise drawn.
    pub fn new(config: SensorConfig) -> Sensors {
        let mut sensors = Sensors {
            config,
            rng: Xoshiro256PlusPlus::seed_from_u64(config.seed),
            bias: [0.0; 12],
            error: [0.0; 12],
        };
        sensors.draw_noise();
        sensors
    }

    pub fn exact(&self) -> bool {
        self.config.exact()
    }

    /// The next tick, `dt` after the last: the bias walks (`b += sigma_b sqrt(dt) w`), then new noise. The order
    /// of the draws is fixed (12 bias increments, then 12 noise values, states in order), whatever is switched
    /// on, so that one group's setting never shifts another group's numbers.
    pub fn tick(&mut self, dt: f64) {
        if self.exact() {
            return;
        }
        let root = dt.sqrt();
        for i in 0..12 {
            let w: f64 = self.rng.sample(StandardNormal);
            self.bias[i] += self.config.bias[i / 3] * root * w;
        }
        self.draw_noise();
    }

    fn draw_noise(&mut self) {
        if self.exact() {
            return;
        }
        for i in 0..12 {
            let w: f64 = self.rng.sample(StandardNormal);
            self.error[i] = self.bias[i] + self.config.noise[i / 3] * w;
        }
    }

    /// The state as the sensors report it now: the truth plus the error of the last tick, the angles wrapped to
    /// [-pi, pi). With exact sensors, the truth itself.
    pub fn measure(&self, x: &State) -> State {
        if self.exact() {
            return *x;
        }
        let mut m = *x;
        for i in 0..12 {
            m[i] += self.error[i];
        }
        for i in 3..6 {
            m[i] = ssa(m[i]);
        }
        m
    }

    /// The error in effect (measurement minus truth, before the angles wrap).
    pub fn error(&self) -> [f64; 12] {
        self.error
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn stats(v: &[f64]) -> (f64, f64) {
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0);
        (mean, var.sqrt())
    }

    #[test]
    fn exact_sensors_report_the_truth_and_draw_nothing() {
        let mut s = Sensors::new(SensorConfig::default());
        let rng = s.rng.clone();
        let x = State::from_fn(|i, _| (i as f64 - 5.5) * 0.37);
        s.tick(0.1);
        assert_eq!(s.measure(&x), x);
        assert_eq!(s.rng, rng);
    }

    #[test]
    fn noise_has_its_standard_deviation_per_group_and_no_correlation_between_groups() {
        let config = SensorConfig {
            noise: [0.2, 0.01, 0.05, 0.003],
            bias: [0.0; 4],
            seed: 7,
        };
        let mut s = Sensors::new(config);
        let n = 20_000;
        let mut errors: Vec<Vec<f64>> = (0..12).map(|_| Vec::with_capacity(n)).collect();
        for _ in 0..n {
            for (i, e) in s.error().iter().enumerate() {
                errors[i].push(*e);
            }
            s.tick(0.1);
        }
        for (i, e) in errors.iter().enumerate() {
            let sigma = config.noise[i / 3];
            let (mean, sd) = stats(e);
            // 5 standard errors of the mean and about 4 of the standard deviation (sd/sqrt(2n)).
            assert!(
                mean.abs() < 5.0 * sigma / (n as f64).sqrt(),
                "state {i}: mean {mean}"
            );
            assert!(
                (sd / sigma - 1.0).abs() < 0.02,
                "state {i}: sd {sd} for {sigma}"
            );
        }
        // Correlation between a state of each group and one of every other group (and within a group).
        for (a, b) in [(0, 3), (1, 7), (5, 10), (6, 11), (0, 1)] {
            let (ma, sa) = stats(&errors[a]);
            let (mb, sb) = stats(&errors[b]);
            let cov = errors[a]
                .iter()
                .zip(&errors[b])
                .map(|(x, y)| (x - ma) * (y - mb))
                .sum::<f64>()
                / (n as f64 - 1.0);
            let rho = cov / (sa * sb);
            assert!(
                rho.abs() < 4.0 / (n as f64).sqrt(),
                "states {a} and {b}: correlation {rho}"
            );
        }
        // From tick to tick, white: no correlation with the previous tick.
        let e = &errors[2];
        let (m, sd) = stats(e);
        let lag1 =
            e.windows(2).map(|w| (w[0] - m) * (w[1] - m)).sum::<f64>() / ((n - 1) as f64 * sd * sd);
        assert!(
            lag1.abs() < 4.0 / (n as f64).sqrt(),
            "lag-1 correlation {lag1}"
        );
    }

    #[test]
    fn the_bias_walks_with_its_intensity() {
        // Var(b(t)) = sigma_b^2 t: over many independent runs of 100 ticks (10 s), sd sigma_b sqrt(10).
        let sigma_b = 0.03;
        let finals: Vec<f64> = (0..4000)
            .map(|seed| {
                let mut s = Sensors::new(SensorConfig {
                    noise: [0.0; 4],
                    bias: [0.0, 0.0, sigma_b, 0.0],
                    seed,
                });
                for _ in 0..100 {
                    s.tick(0.1);
                }
                assert_eq!(s.error()[0], 0.0, "position has no bias");
                s.error()[6]
            })
            .collect();
        let (mean, sd) = stats(&finals);
        let expected = sigma_b * 10f64.sqrt();
        assert!(mean.abs() < 4.0 * expected / 4000f64.sqrt(), "mean {mean}");
        assert!(
            (sd / expected - 1.0).abs() < 0.05,
            "sd {sd} against {expected}"
        );
    }

    #[test]
    fn angles_stay_wrapped_and_a_group_never_shifts_another_groups_numbers() {
        let noisy = |noise: [f64; 4]| {
            let mut s = Sensors::new(SensorConfig {
                noise,
                bias: [0.0; 4],
                seed: 3,
            });
            s.tick(0.1);
            s.error()
        };
        let both = noisy([0.2, 0.01, 0.0, 0.0]);
        let position = noisy([0.2, 0.0, 0.0, 0.0]);
        assert_eq!(&both[..3], &position[..3]);
        let mut x = State::zeros();
        x[5] = std::f64::consts::PI - 1e-9;
        let s = Sensors::new(SensorConfig {
            noise: [0.0, 0.5, 0.0, 0.0],
            bias: [0.0; 4],
            seed: 1,
        });
        let m = s.measure(&x);
        assert!((-std::f64::consts::PI..std::f64::consts::PI).contains(&m[5]));
    }

    #[test]
    fn first_draws_are_stable() {
        // Regression values for seed 0 with unit noise: a change of generator, version or draw order shows here.
        let mut s = Sensors::new(SensorConfig {
            noise: [1.0; 4],
            bias: [1.0; 4],
            seed: 0,
        });
        let first = s.error();
        s.tick(0.1);
        let second = s.error();
        let got = [first[0], first[11], second[0], second[11]];
        let expected = [
            -0.29280329860470816,
            -1.9462432319533063,
            -0.8566968080586853,
            -0.7873390737839853,
        ];
        assert_eq!(got, expected, "{got:?}");
    }
}
