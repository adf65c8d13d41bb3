//! The built-in ocean current (MODEL.md §7): none, constant, or a Gauss-Markov random-walk intensity in a fixed
//! direction. Its random state is part of the instance state.

use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_distr::StandardNormal;
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::{FRAC_PI_4, PI};

#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum CurrentKind {
    InputOnly,
    GaussMarkov,
    Constant,
}

#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CurrentConfig {
    pub kind: CurrentKind,
    pub seed: u64,
    pub v_min: f64,
    pub v_max: f64,
    pub mu: f64,
    pub v0: f64,
    pub alpha: f64,
    pub beta: f64,
    /// Draw `V0`, `alpha`, `beta` from the training distribution instead.
    pub randomize: bool,
}

impl Default for CurrentConfig {
    fn default() -> Self {
        CurrentConfig {
            kind: CurrentKind::InputOnly,
            seed: 0,
            v_min: 0.5,
            v_max: 1.0,
            mu: 0.2,
            v0: 0.75,
            alpha: FRAC_PI_4,
            beta: PI / 6.0,
            randomize: false,
        }
    }
}

/// The current model's evolving state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Current {
    config: CurrentConfig,
    intensity: f64,
    direction: Vector3<f64>,
    rng: Xoshiro256PlusPlus,
}

/// Unit NED direction `[c(alpha)c(beta), s(beta), s(alpha)c(beta)]`.
pub fn direction(alpha: f64, beta: f64) -> Vector3<f64> {
    Vector3::new(
        alpha.cos() * beta.cos(),
        beta.sin(),
        alpha.sin() * beta.cos(),
    )
}

impl Current {
    pub fn new(config: CurrentConfig) -> Current {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(config.seed);
        let (v0, alpha, beta) = if config.randomize {
            let v0 = rng.gen_range(0.5..1.0);
            let alpha = rng.gen_range(-PI..PI);
            let beta = rng.gen_range(-FRAC_PI_4..FRAC_PI_4);
            (v0, alpha, beta)
        } else {
            (config.v0, config.alpha, config.beta)
        };
        Current {
            config,
            intensity: v0,
            direction: direction(alpha, beta),
            rng,
        }
    }

    pub fn intensity(&self) -> f64 {
        self.intensity
    }

    /// The built-in current's NED velocity.
    pub fn velocity(&self) -> Vector3<f64> {
        match self.config.kind {
            CurrentKind::InputOnly => Vector3::zeros(),
            CurrentKind::GaussMarkov | CurrentKind::Constant => self.direction * self.intensity,
        }
    }

    /// One Gauss-Markov step of `dt` (no-op for the other kinds).
    pub fn tick(&mut self, dt: f64) {
        if self.config.kind != CurrentKind::GaussMarkov {
            return;
        }
        let c = &self.config;
        let w: f64 = self.rng.sample(StandardNormal);
        let v = self.intensity;
        let v_dot = if (v >= c.v_max && w >= 0.0) || (v <= c.v_min && w <= 0.0) {
            0.0
        } else {
            -c.mu * v + w
        };
        let v_new = v + v_dot * dt;
        self.intensity = 0.99 * v + 0.01 * v_new;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gauss_markov(seed: u64) -> Current {
        Current::new(CurrentConfig {
            kind: CurrentKind::GaussMarkov,
            seed,
            ..CurrentConfig::default()
        })
    }

    #[test]
    fn test_current_points_down_and_north_east() {
        let c = Current::new(CurrentConfig {
            kind: CurrentKind::Constant,
            ..CurrentConfig::default()
        });
        let v = c.velocity();
        assert!(
            (v - Vector3::new(0.459279, 0.375, 0.459279)).norm() < 1e-6,
            "{v}"
        );
        assert!((v.norm() - 0.75).abs() < 1e-12);
        assert_eq!(
            Current::new(CurrentConfig::default()).velocity(),
            Vector3::zeros()
        );
    }

    #[test]
    fn gauss_markov_stays_in_its_band_with_the_expected_increments() {
        let mut a = gauss_markov(11);
        let mut b = gauss_markov(11);
        let (mut lo, mut hi, mut sum) = (f64::MAX, f64::MIN, 0.0);
        let (mut inc_sum, mut inc_sq, mut inc_n) = (0.0, 0.0, 0usize);
        let n = 200_000;
        for _ in 0..n {
            let before = a.intensity();
            a.tick(0.1);
            b.tick(0.1);
            let v = a.intensity();
            lo = lo.min(v);
            hi = hi.max(v);
            sum += v;
            if before > 0.55 && before < 0.95 {
                // Inside the band: dV = 0.01 (-mu V + w) dt, so its std is 0.01 dt = 1e-3.
                let d = v - before;
                inc_sum += d;
                inc_sq += d * d;
                inc_n += 1;
            }
        }
        assert_eq!(a, b);
        // Each step moves V by about 1e-3, so it overshoots a bound only slightly.
        assert!(lo > 0.5 - 0.005 && hi < 1.0 + 0.005, "range [{lo}, {hi}]");
        // The decay -mu V pulls the intensity down onto V_min, where the walk spends most of its time.
        let mean = sum / n as f64;
        assert!(mean > 0.5 && mean < 0.65, "mean {mean}");
        assert!(inc_n > 1000, "{inc_n} interior steps");
        let m = inc_sum / inc_n as f64;
        let std = (inc_sq / inc_n as f64 - m * m).sqrt();
        assert!((std - 1e-3).abs() < 5e-5, "increment std {std}");
        // Its direction is fixed: the velocity stays parallel to the initial one.
        let d = a.velocity().normalize();
        assert!((d - direction(FRAC_PI_4, PI / 6.0)).norm() < 1e-12);
    }

    #[test]
    fn randomized_draws_lie_in_the_training_distribution() {
        let mut alphas = Vec::new();
        for seed in 0..500 {
            let c = Current::new(CurrentConfig {
                kind: CurrentKind::GaussMarkov,
                seed,
                randomize: true,
                ..CurrentConfig::default()
            });
            assert!((0.5..1.0).contains(&c.intensity()));
            let d = c.direction;
            let beta = d.y.asin();
            assert!(beta.abs() <= FRAC_PI_4 + 1e-12);
            alphas.push(d.z.atan2(d.x));
        }
        assert!(alphas.iter().any(|a| *a < -2.5) && alphas.iter().any(|a| *a > 2.5));
    }

    #[test]
    fn first_draws_are_stable() {
        // Regression values for seed 0: a change of generator or version shows here first.
        let mut c = gauss_markov(0);
        for _ in 0..10 {
            c.tick(0.1);
        }
        assert_eq!(c.intensity(), REGRESSION_V10);
    }

    const REGRESSION_V10: f64 = 0.7451293412723237;
}
