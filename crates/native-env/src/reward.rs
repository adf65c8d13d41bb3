//! The environments' rewards, term by term in the order of `auv_fmu_gym/envs/rewards.py`, so that every reward is
//! bitwise the Python one: the same IEEE operations in the same order (`-k * x * x` is `((-k) * x) * x` there,
//! `w * a * a` is `(w * a) * a`), and `exp` is the C library's, which CPython's `math.exp` calls too. The numbers
//! (weights, widths, indices, scales) are not repeated here: Python hands them over from `rewards.py`
//! (`auv_fmu_gym.fmu.native`), and python/tests/test_native.py compares every variant bitwise.

/// `(index, weight)` of one observation term.
pub type Term = (usize, f64);

/// One reward variant with its constants.
#[derive(Clone, Debug, PartialEq)]
pub enum Reward {
    /// `rewards.end_to_end` (and `_metres`): `sum alpha[k] |obs[k]|` over `terms` in their order, plus, with
    /// `metres = Some((scale_minus_one, e, h))`, `scale_minus_one * (alpha[e] |obs[e]| + alpha[h] |obs[h]|)`.
    EndToEnd {
        terms: Vec<Term>,
        metres: Option<(f64, Term, Term)>,
    },
    /// `rewards._gaussian(obs[angle], obs[track] * scale, command)` (`cross_track`, `vertical_track_gaussian_metres`),
    /// plus `wide = Some((weight, width))`: `weight * (1 - exp(-width * h * h))` with `h = obs[track] * scale`.
    Gaussian {
        angle: usize,
        track: usize,
        scale: f64,
        weights: [f64; 3],
        width: f64,
        wide: Option<(f64, f64)>,
    },
    /// `rewards.vertical_track`: `w1 a a + w2 h h + w3 c c` with `h = obs[track] * scale`, plus
    /// `gauss = Some((weight, width))` (`vertical_track_metres_gauss`).
    Quadratic {
        angle: usize,
        track: usize,
        scale: f64,
        weights: [f64; 3],
        gauss: Option<(f64, f64)>,
    },
    /// `rewards.path_colav`: `path * r_path + avoid * r_colav - phi^2 - p^2 - fin * c0^2 - fin * c1^2` with
    /// `r_path = -obs[chi]^2 - obs[upsilon]^2` and `r_colav = -(sum_k (w_k / (scale * m_k * m_k))^2) / weight_sum`,
    /// `m_k = max(1 - obs[sonar + k], epsilon)`, summed in the readings' order from the first.
    Colav(Box<Colav>),
}

/// The constants and indices of [`Reward::Colav`].
#[derive(Clone, Debug, PartialEq)]
pub struct Colav {
    pub chi: usize,
    pub upsilon: usize,
    pub phi: usize,
    pub p: usize,
    /// The first of the readings' outputs (as many as `ray_weights`).
    pub sonar: usize,
    pub ray_weights: Vec<f64>,
    pub weight_sum: f64,
    /// `[path, avoid, fin]`.
    pub weights: [f64; 3],
    pub scale: f64,
    pub epsilon: f64,
    /// `rewards.path_colav_track`'s term: `(e, h, weight, width)`, adding `weight * (1 - exp(-width * (e^2 + h^2)))`
    /// with `e = obs[e]`, `h = obs[h]` (m).
    pub track: Option<(usize, usize, f64, f64)>,
}

impl Reward {
    /// The largest observation index the reward reads (the caller checks it against the output row).
    pub fn max_index(&self) -> usize {
        match self {
            Reward::EndToEnd { terms, metres } => {
                let m = terms.iter().map(|(i, _)| *i).max().unwrap_or(0);
                metres.map_or(m, |(_, (e, _), (h, _))| m.max(e).max(h))
            }
            Reward::Gaussian { angle, track, .. } | Reward::Quadratic { angle, track, .. } => {
                (*angle).max(*track)
            }
            Reward::Colav(c) => [
                c.chi,
                c.upsilon,
                c.phi,
                c.p,
                c.sonar + c.ray_weights.len().max(1) - 1,
                c.track.map_or(0, |(e, h, _, _)| e.max(h)),
            ]
            .into_iter()
            .max()
            .unwrap_or(0),
        }
    }

    /// How many of the clamped actions the reward reads: none (end-to-end), the fin (one fin), both fins (colav).
    pub fn commands(&self) -> usize {
        match self {
            Reward::EndToEnd { .. } => 0,
            Reward::Gaussian { .. } | Reward::Quadratic { .. } => 1,
            Reward::Colav(_) => 2,
        }
    }

    /// The reward for the outputs after the step (`obs` first) and the clamped actions the step applied (at least
    /// [`Reward::commands`] of them).
    #[inline]
    pub fn eval(&self, obs: &[f64], commands: &[f64]) -> f64 {
        match self {
            Reward::EndToEnd { terms, metres } => {
                let mut sum = 0.0;
                for (k, &(i, a)) in terms.iter().enumerate() {
                    // Python's sum starts with the first term, not with 0.0 + it (the same value unless -0.0).
                    sum = if k == 0 {
                        a * obs[i].abs()
                    } else {
                        sum + a * obs[i].abs()
                    };
                }
                match metres {
                    None => sum,
                    Some((s, (e, ae), (h, ah))) => {
                        sum + s * (ae * obs[*e].abs() + ah * obs[*h].abs())
                    }
                }
            }
            Reward::Gaussian {
                angle,
                track,
                scale,
                weights,
                width,
                wide,
            } => {
                let t = obs[*track] * scale;
                let r = gaussian(obs[*angle], t, commands[0], weights, *width);
                match wide {
                    None => r,
                    Some((w, k)) => r + w * (1.0 - (-k * t * t).exp()),
                }
            }
            Reward::Quadratic {
                angle,
                track,
                scale,
                weights,
                gauss,
            } => {
                let [w1, w2, w3] = *weights;
                let a = obs[*angle];
                let h = obs[*track] * scale;
                let c = commands[0];
                let r = w1 * a * a + w2 * h * h + w3 * c * c;
                match gauss {
                    None => r,
                    Some((w, k)) => r + w * (1.0 - (-k * h * h).exp()),
                }
            }
            Reward::Colav(c) => {
                let (chi, ups) = (obs[c.chi], obs[c.upsilon]);
                let r_path = -chi * chi - ups * ups;
                let readings = &obs[c.sonar..c.sonar + c.ray_weights.len()];
                let mut sum = 0.0;
                for (k, (&w, &closeness)) in c.ray_weights.iter().zip(readings).enumerate() {
                    let m = (1.0 - closeness).max(c.epsilon);
                    let q = w / (c.scale * (m * m));
                    // numpy's cumsum starts with the first term
                    sum = if k == 0 { q * q } else { sum + q * q };
                }
                let r_colav = -sum / c.weight_sum;
                let [path, avoid, fin] = c.weights;
                let (phi, p) = (obs[c.phi], obs[c.p]);
                let (rudder, elevator) = (commands[0], commands[1]);
                let r = path * r_path + avoid * r_colav
                    - phi * phi
                    - p * p
                    - fin * rudder * rudder
                    - fin * elevator * elevator;
                match c.track {
                    None => r,
                    Some((e, h, w, k)) => {
                        let d2 = obs[e] * obs[e] + obs[h] * obs[h];
                        r + w * (1.0 - (-k * d2).exp())
                    }
                }
            }
        }
    }
}

/// `rewards._gaussian`.
#[inline]
fn gaussian(angle: f64, track: f64, command: f64, weights: &[f64; 3], k: f64) -> f64 {
    let [w1, w2, w3] = *weights;
    w1 * (1.0 - (-k * angle * angle).exp())
        + w2 * (1.0 - (-k * track * track).exp())
        + w3 * (1.0 - (-k * command * command).exp())
}

#[cfg(test)]
mod tests {
    use super::*;

    const CT: [f64; 3] = [-0.02, -0.05, -0.01];

    impl Reward {
        fn eval0(&self, obs: &[f64], command: f64) -> f64 {
            self.eval(obs, &[command])
        }
    }

    /// The colav reward on 3 x 3 readings after chi, upsilon, phi, p.
    fn colav() -> Reward {
        let f = [0.0, 1.0, 0.0];
        let ray_weights: Vec<f64> = (0..9).map(|k| f[k % 3] * f[k / 3] + 0.05).collect();
        Reward::Colav(Box::new(Colav {
            chi: 0,
            upsilon: 1,
            phi: 2,
            p: 3,
            sonar: 4,
            weight_sum: ray_weights.iter().sum(),
            ray_weights,
            weights: [0.6, 0.4, 0.1],
            scale: 12.5,
            epsilon: 0.05,
            track: None,
        }))
    }

    #[test]
    fn the_track_term_prices_the_distance_from_the_path_and_saturates() {
        let Reward::Colav(mut c) = colav() else {
            unreachable!()
        };
        let plain = Reward::Colav(c.clone());
        c.track = Some((13, 14, -0.05, 0.04));
        let track = Reward::Colav(c);
        assert_eq!(track.max_index(), 14);
        let mut obs = [0.0; 15];
        let at = |r: &Reward, o: &[f64]| r.eval(o, &[0.0, 0.0]);
        assert_eq!(
            at(&track, &obs),
            at(&plain, &obs),
            "on the path it costs nothing"
        );
        (obs[13], obs[14]) = (3.0, 4.0); // 5 m off the path
        let off = at(&track, &obs) - at(&plain, &obs);
        assert!(
            (off - (-0.05 * (1.0 - (-1.0f64).exp()))).abs() < 1e-15,
            "{off}"
        );
        (obs[13], obs[14]) = (300.0, -400.0);
        assert!(
            (at(&track, &obs) - at(&plain, &obs) + 0.05).abs() < 1e-15,
            "saturates at the weight"
        );
    }

    #[test]
    fn the_colav_reward_costs_closeness_most_in_the_centre_and_saturates_at_contact() {
        let r = colav();
        let mut obs = [0.0; 13];
        let clear = r.eval(&obs, &[0.0, 0.0]);
        // nothing in range: the floor of the closeness penalty, (w / 12.5)^2 summed, times 0.4
        let w: Vec<f64> = (0..9)
            .map(|k| [0.0, 1.0, 0.0][k % 3] * [0.0, 1.0, 0.0][k / 3] + 0.05)
            .collect();
        let floor =
            -0.4 * w.iter().map(|w| (w / 12.5) * (w / 12.5)).sum::<f64>() / w.iter().sum::<f64>();
        assert!((clear - floor).abs() < 1e-15, "{clear} {floor}");
        obs[4 + 4] = 0.5; // the centre ray half way
        let centre = r.eval(&obs, &[0.0, 0.0]);
        obs[4 + 4] = 0.0;
        obs[4] = 0.5; // a corner ray, the same closeness
        let corner = r.eval(&obs, &[0.0, 0.0]);
        assert!(
            centre < corner && corner < clear,
            "{centre} {corner} {clear}"
        );
        obs[4] = 0.0;
        obs[4 + 4] = 0.96;
        let contact = r.eval(&obs, &[0.0, 0.0]);
        obs[4 + 4] = 1.0;
        assert_eq!(
            contact,
            r.eval(&obs, &[0.0, 0.0]),
            "1 - c is floored at 0.05"
        );
        // both fins, roll, roll rate and the path errors each cost their square
        let base = r.eval(&[0.0; 13], &[0.0, 0.0]);
        let mut o = [0.0; 13];
        o[2] = 0.3;
        assert!((r.eval(&o, &[0.0, 0.0]) - (base - 0.09)).abs() < 1e-15);
        assert!((r.eval(&[0.0; 13], &[0.5, -0.5]) - (base - 0.05)).abs() < 1e-15);
        o = [0.0; 13];
        o[0] = 0.5;
        o[1] = -0.5;
        assert!((r.eval(&o, &[0.0, 0.0]) - (base - 0.6 * 0.5)).abs() < 1e-15);
    }

    #[test]
    fn the_gaussian_reward_is_zero_on_the_path_and_falls_with_every_error() {
        let r = Reward::Gaussian {
            angle: 0,
            track: 1,
            scale: 25.0,
            weights: CT,
            width: 5.0,
            wide: None,
        };
        assert_eq!(r.eval0(&[0.0, 0.0], 0.0), 0.0);
        let base = r.eval0(&[0.01, 0.0], 0.0);
        assert!(base < 0.0);
        // the same error of either sign costs the same; more error costs more
        assert_eq!(base, r.eval0(&[-0.01, 0.0], 0.0));
        assert!(r.eval0(&[0.02, 0.0], 0.0) < base);
        // 1 m of track error (0.04 normalized, x 25): w2 (1 - exp(-5))
        let e = r.eval0(&[0.0, 0.04], 0.0);
        assert!((e - (-0.05 * (1.0 - (-5.0f64).exp()))).abs() < 1e-12, "{e}");
        // saturates at the sum of the weights
        assert!((r.eval0(&[10.0, 10.0], 10.0) - CT.iter().sum::<f64>()).abs() < 1e-12);
    }

    #[test]
    fn the_quadratic_reward_is_the_weighted_squares() {
        let r = Reward::Quadratic {
            angle: 0,
            track: 1,
            scale: 1.0,
            weights: [-0.02, -0.05, -0.01],
            gauss: None,
        };
        let got = r.eval0(&[0.5, -0.2], 0.3);
        let want = -0.02 * 0.25 - 0.05 * 0.04 - 0.01 * 0.09;
        assert!((got - want).abs() < 1e-15, "{got} vs {want}");
    }

    #[test]
    fn the_end_to_end_reward_sums_absolute_values_and_metres_adds_the_track_terms() {
        let terms = vec![(0, -1.0), (2, -2.0)];
        let paper = Reward::EndToEnd {
            terms: terms.clone(),
            metres: None,
        };
        assert_eq!(paper.eval0(&[-1.0, 100.0, 0.5], 0.0), -2.0);
        let metres = Reward::EndToEnd {
            terms,
            metres: Some((24.0, (0, -1.0), (2, -2.0))),
        };
        assert_eq!(metres.eval0(&[-1.0, 100.0, 0.5], 0.0), -2.0 + 24.0 * -2.0);
        assert_eq!(metres.max_index(), 2);
    }
}
