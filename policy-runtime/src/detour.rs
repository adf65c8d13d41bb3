//! The rule with a memory (`auv-fmu-detour` JSON, written by `auv-fmu-gym tune-avoidance --method detour`): the
//! FMU's gap-seeking rule (docs/COLAV.md, "The classical rule") given what its failures ask for, flown by the master
//! through the autopilots' course and elevation setpoints as the potential field is ([`crate::field`]):
//!
//! 1. **a memory of the detour**: while a detour lasts, the free ray nearest the remembered detour direction is
//!    taken, not the one nearest the path's. The rule chooses afresh at every update; before a wide obstacle the
//!    nearest free ray changes sides as the vehicle turns, and it circles in front of the horizontal wall;
//! 2. **hysteresis**: a detour ends only when the path's own direction has been free for more than `hold` sonar
//!    updates in a row, so that the vehicle clears the obstacle's edge before it turns back;
//! 3. **with no free ray, a turn away**: 90 degrees to the detour's side (starboard without one) at the pose's
//!    elevation. The rule turns to the ray of the lowest closeness, which in a cup is a gap narrower than the
//!    vehicle; the way out of a dead end is back.
//!
//! The blocking is the rule's (a ray sees an obstacle nearer than `distance`; each blocked ray blocks its
//! neighbours within `margin`), from the held readings and the pose they were taken at; the targets move by the
//! fraction `gain` of the way from the path's to the chosen direction. Ties between free rays go to the smaller
//! elevation change, then to starboard, each within 1e-9 rad.

use std::collections::BTreeMap;
use std::f64::consts::FRAC_PI_2;

use crate::field::{ray_angle, ssa, Sonar, RAYS, READINGS};

pub const FORMAT: &str = "auv-fmu-detour";
pub const VERSION: u32 = 1;
/// Each parameter's rule as a refusal states it.
const RULES: [crate::gains::Rule; 4] = [
    (
        "detour.distance",
        "the blocking distance is a finite number >= 0 (m)",
        |v| v >= 0.0,
    ),
    (
        "detour.margin",
        "the blocking margin is a finite number >= 0 (rad)",
        |v| v >= 0.0,
    ),
    (
        "detour.gain",
        "the gain is a finite number from 0 to 1",
        |v| (0.0..=1.0).contains(&v),
    ),
    (
        "detour.hold",
        "the hold is a whole number of sonar updates from 0 to 1000",
        |v| (0.0..=1000.0).contains(&v) && v.fract() == 0.0,
    ),
];
/// Angles this close count as equal when free rays are compared (rad).
const TIE: f64 = 1e-9;

/// Whether `text` is a detour document (its `format` field).
pub fn is_detour(text: &str) -> bool {
    crate::gains::has_format(text, FORMAT)
}

/// The parameters of a document, checked: every one of `RULES`' names and no other, each by its rule.
pub fn parse(text: &str) -> Result<BTreeMap<String, f64>, String> {
    crate::gains::checked_parameters(text, FORMAT, VERSION, "the detour rule", &RULES)
}

/// Angular distance between two directions given by azimuth and elevation (the great-circle angle).
fn separation(a1: f64, e1: f64, a2: f64, e2: f64) -> f64 {
    let c = e1.sin() * e2.sin() + e1.cos() * e2.cos() * (a1 - a2).cos();
    c.clamp(-1.0, 1.0).acos()
}

/// One flight's rule: the parameters, the blocking of the last readings and their pose, and the detour.
#[derive(Clone, Debug)]
pub struct Detour {
    distance: f64,
    margin: f64,
    gain: f64,
    hold: usize,
    sonar: Sonar,
    pose: (f64, f64),
    blocked: [bool; READINGS],
    /// The remembered detour direction (course, elevation) in the NED frame.
    detour: Option<(f64, f64)>,
    /// Sonar updates in a row at which the path's direction was free.
    free_run: usize,
}

impl Detour {
    pub fn new(parameters: &BTreeMap<String, f64>, sonar: Sonar) -> Detour {
        Detour {
            distance: parameters["detour.distance"],
            margin: parameters["detour.margin"],
            gain: parameters["detour.gain"],
            hold: parameters["detour.hold"] as usize,
            sonar,
            pose: (0.0, 0.0),
            blocked: [false; READINGS],
            detour: None,
            free_run: 0,
        }
    }

    /// The rule's blocking of `readings` (fmu-src/model/avoidance.rs, steps 1 and 2).
    fn block(&mut self, readings: &[f64]) {
        let s = self.sonar;
        let threshold = 1.0 - self.distance / s.range;
        let reach_h = (self.margin * (RAYS - 1) as f64 / s.span_horizontal + 1e-9).floor() as usize;
        let reach_v = (self.margin * (RAYS - 1) as f64 / s.span_vertical + 1e-9).floor() as usize;
        self.blocked = [false; READINGS];
        for j in 0..RAYS {
            for i in 0..RAYS {
                if readings[RAYS * j + i] > threshold {
                    for jj in j.saturating_sub(reach_v)..(j + reach_v + 1).min(RAYS) {
                        for ii in i.saturating_sub(reach_h)..(i + reach_h + 1).min(RAYS) {
                            self.blocked[RAYS * jj + ii] = true;
                        }
                    }
                }
            }
        }
    }

    /// The free ray nearest the fan direction (`h`, `v`): the least separation, then (within [`TIE`]) the least
    /// elevation change, then the most starboard.
    fn nearest_free(&self, h: f64, v: f64) -> Option<usize> {
        let s = self.sonar;
        let angles = |k: usize| {
            (
                ray_angle(k % RAYS, s.span_horizontal),
                ray_angle(k / RAYS, s.span_vertical),
            )
        };
        // each free ray's separation, once (a blocked ray's is never the least)
        let mut separation_of = [f64::INFINITY; READINGS];
        for k in (0..READINGS).filter(|k| !self.blocked[*k]) {
            let (a, e) = angles(k);
            separation_of[k] = separation(a, e, h, v);
        }
        let least = separation_of.iter().copied().fold(f64::INFINITY, f64::min);
        if !least.is_finite() {
            return None;
        }
        let near = |k: &usize| separation_of[*k] <= least + TIE;
        let flattest = (0..READINGS)
            .filter(near)
            .map(|k| (angles(k).1 - v).abs())
            .fold(f64::INFINITY, f64::min);
        (0..READINGS)
            .filter(near)
            .filter(|k| (angles(*k).1 - v).abs() <= flattest + TIE)
            .max_by(|a, b| angles(*a).0.total_cmp(&angles(*b).0))
    }

    /// The nearest ray to the fan direction (`h`, `v`), clamped into the fan.
    fn nearest_ray(&self, h: f64, v: f64) -> usize {
        let nearest = |x: f64, span: f64| {
            let k = ((x + 0.5 * span) * (RAYS - 1) as f64 / span).round();
            k.clamp(0.0, (RAYS - 1) as f64) as usize
        };
        RAYS * nearest(v, self.sonar.span_vertical) + nearest(h, self.sonar.span_horizontal)
    }

    /// The targets (chi_d, upsilon_d) at communication point `k` from the `readings` and the pose signals (psi,
    /// theta, chi_los, upsilon_los).
    pub fn targets(&mut self, k: usize, readings: &[f64], pose: &[f64; 4]) -> (f64, f64) {
        let [psi, theta, chi_los, upsilon_los] = *pose;
        let updated = k.is_multiple_of(self.sonar.period);
        if updated {
            self.pose = (psi, theta);
            self.block(readings);
        }
        let (psi_p, theta_p) = self.pose;
        let free_ahead =
            !self.blocked[self.nearest_ray(ssa(chi_los - psi_p), upsilon_los - theta_p)];
        if updated {
            self.free_run = if free_ahead { self.free_run + 1 } else { 0 };
        }
        if free_ahead && (self.detour.is_none() || self.free_run > self.hold) {
            self.detour = None;
            return (chi_los, upsilon_los);
        }
        let (chi_ref, upsilon_ref) = self.detour.unwrap_or((chi_los, upsilon_los));
        let direction = match self.nearest_free(ssa(chi_ref - psi_p), upsilon_ref - theta_p) {
            Some(r) => (
                psi_p + ray_angle(r % RAYS, self.sonar.span_horizontal),
                theta_p + ray_angle(r / RAYS, self.sonar.span_vertical),
            ),
            None => {
                // nothing free: turn away to the detour's side, starboard without one
                let side = match self.detour {
                    Some((chi, _)) if ssa(chi - psi_p) < 0.0 => -1.0,
                    _ => 1.0,
                };
                (psi_p + side * FRAC_PI_2, theta_p)
            }
        };
        self.detour = Some(direction);
        (
            chi_los + self.gain * ssa(direction.0 - chi_los),
            upsilon_los + self.gain * (direction.1 - upsilon_los),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(parameters: &str) -> String {
        format!(r#"{{"format": "{FORMAT}", "version": 1, "parameters": {parameters}}}"#)
    }

    const FULL: &str =
        r#"{"detour.distance": 15.0, "detour.margin": 0.26, "detour.gain": 1.0, "detour.hold": 3}"#;

    fn rule() -> Detour {
        Detour::new(
            &parse(&doc(FULL)).unwrap(),
            Sonar {
                range: 25.0,
                span_horizontal: 140f64.to_radians(),
                span_vertical: 140f64.to_radians(),
                period: 10,
            },
        )
    }

    /// Readings that see an obstacle at `d` m in the rays of columns `columns` and rows `rows`.
    fn wall(columns: std::ops::Range<usize>, rows: std::ops::Range<usize>, d: f64) -> Vec<f64> {
        let mut out = vec![0.0; READINGS];
        for j in rows {
            for i in columns.clone() {
                out[RAYS * j + i] = 1.0 - d / 25.0;
            }
        }
        out
    }

    #[test]
    fn reads_the_rule_and_refuses_what_is_not_it() {
        assert_eq!(parse(&doc(FULL)).unwrap()["detour.hold"], 3.0);
        assert!(is_detour(&doc("{}")) && !is_detour(r#"{"format": "auv-fmu-avoidance"}"#));
        for (bad, why) in [
            (
                FULL.replace("\"detour.hold\": 3", "\"detour.hold\": 2.5"),
                "detour.hold = 2.5: the hold is a whole number of sonar updates from 0 to 1000",
            ),
            (
                FULL.replace("1.0", "1.5"),
                "detour.gain = 1.5: the gain is a finite number from 0 to 1",
            ),
            (
                FULL.replace("\"detour.hold\": 3", "\"field.memory\": 0.5"),
                "\"field.memory\" is no parameter of the detour rule",
            ),
        ] {
            let e = parse(&doc(&bad)).unwrap_err();
            assert!(e.contains(why), "{e}");
        }
    }

    #[test]
    fn a_free_way_leaves_the_targets_as_they_are() {
        let mut r = rule();
        assert_eq!(
            r.targets(0, &vec![0.0; READINGS], &[0.1, 0.0, 0.3, -0.1]),
            (0.3, -0.1)
        );
    }

    #[test]
    fn the_detour_keeps_its_side_and_outlasts_the_obstacle_by_the_hold() {
        let mut r = rule();
        // a wall ahead, a little wider to port: the way is starboard
        let ahead = wall(3..10, 0..RAYS, 8.0);
        let (chi, _) = r.targets(0, &ahead, &[0.0; 4]);
        assert!(chi > 0.3, "{chi}");
        // the vehicle turned so that the wall now extends further to starboard of the path's direction: the rule
        // afresh would go port; the memory keeps starboard
        let shifted = wall(5..13, 0..RAYS, 8.0);
        let (chi, _) = r.targets(10, &shifted, &[0.0; 4]);
        assert!(chi > 0.3, "the memory keeps starboard: {chi}");
        let mut fresh = rule();
        let (chi, _) = fresh.targets(0, &shifted, &[0.0; 4]);
        assert!(chi < -0.3, "without memory the way is port: {chi}");
        // the way ahead free again: the detour holds for 3 updates, then ends
        let clear = vec![0.0; READINGS];
        for update in 1..=3 {
            let (chi, _) = r.targets(10 + 10 * update, &clear, &[0.0; 4]);
            assert!(chi > 0.0, "update {update}: held {chi}");
        }
        assert_eq!(r.targets(50, &clear, &[0.0; 4]), (0.0, 0.0));
    }

    #[test]
    fn with_nothing_free_it_turns_away_to_the_detours_side() {
        let mut r = rule();
        let (chi, _) = r.targets(0, &wall(0..RAYS, 0..RAYS, 5.0), &[0.0; 4]);
        assert!(
            (chi - FRAC_PI_2).abs() < 1e-12,
            "starboard without a detour: {chi}"
        );
        let mut r = rule();
        r.targets(0, &wall(8..RAYS, 0..RAYS, 8.0), &[0.0; 4]); // port is free: a detour to port
        let (chi, _) = r.targets(10, &wall(0..RAYS, 0..RAYS, 5.0), &[0.0; 4]);
        assert!(
            (chi + FRAC_PI_2).abs() < 1e-12,
            "to the detour's side: {chi}"
        );
    }
}
