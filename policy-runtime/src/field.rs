//! The potential-field avoidance (`auv-fmu-potential-field` JSON, written by `auv-fmu-gym tune-avoidance --method
//! field`): the second classical family beside the FMU's gap-seeking rule, flown by the master through the
//! autopilots' external course and elevation setpoints, so that the FMU is the same one the rule flies.
//!
//! It is the virtual force field of Borenstein and Koren ("Real-time obstacle avoidance for fast mobile robots",
//! IEEE Trans. Systems, Man and Cybernetics 19(5), 1989), Khatib's artificial potential field on range readings,
//! with a circulation about the obstacle as in De Luca and Oriolo's vortex fields ("Local incremental planning for
//! nonholonomic mobile robots", ICRA 1994) that keeps the field from stalling head-on, and a memory of its side:
//!
//! ```text
//! R = (1/15) sum over rays nearer than D of ((D - d_k)/D)^2 b_k        b_k: the ray's unit direction (NED)
//! a = the path's line-of-sight direction (chi_los, upsilon_los)
//! t = a - (a.R^) R^, then  t = (1 - m) t + m t_prev,  t^ = t/|t|       the way along the obstacle, remembered
//! F = a - eta R + c |R| t^        chi_d, upsilon_d = the course and elevation of F
//! ```
//!
//! `d_k = range (1 - closeness_k)` is the ray's reading. Nothing within `D`: the targets are the path's exactly and
//! the memory is cleared; head-on with nothing remembered (t = 0), the way along is starboard. The rays point from
//! the pose the readings were taken at (the sonar updates at the initial pose and every `sonar.period` ticks), as
//! the FMU's rule has them.
//!
//! A file sits in a controller's list like the rule's (`field=policies/colav_field.json`, `+pid_tuned.json`); the
//! fins must stay on their autopilots, which follow the field's targets, and it may not stand beside the rule.

use std::collections::BTreeMap;

pub const FORMAT: &str = "auv-fmu-potential-field";
pub const VERSION: u32 = 1;
/// Each parameter's rule as a refusal states it.
const RULES: [crate::gains::Rule; 4] = [
    (
        "field.distance",
        "the influence distance is a finite number > 0 (m)",
        |v| v > 0.0,
    ),
    (
        "field.repulsion",
        "the repulsion is a finite number >= 0",
        |v| v >= 0.0,
    ),
    (
        "field.circulation",
        "the circulation is a finite number >= 0",
        |v| v >= 0.0,
    ),
    (
        "field.memory",
        "the memory is a finite number from 0 up to, not including, 1",
        |v| (0.0..1.0).contains(&v),
    ),
];
/// The sonar's grid (fmu-src/model/sonar.rs).
pub const RAYS: usize = 15;
pub const READINGS: usize = RAYS * RAYS;
/// The signals the field reads before every step, after the readings.
pub const POSE: [&str; 4] = ["psi", "theta", "chi_los", "upsilon_los"];
/// The inputs it writes, and the switches that make the autopilots follow them.
pub const INPUTS: [&str; 2] = ["chi_d_cmd", "upsilon_d_cmd"];
pub const SWITCHES: [&str; 2] = ["setpoint.course_external", "setpoint.elevation_external"];
/// The sonar's parameters the field reads from the instance once it is initialized.
pub const SONAR: [&str; 3] = [
    "sonar.range",
    "sonar.span_horizontal",
    "sonar.span_vertical",
];
pub const PERIOD: &str = "sonar.period";

/// The names of the readings, `sonar.closeness[1]` to `[225]`.
pub fn readings() -> Vec<String> {
    (1..=READINGS)
        .map(|k| format!("sonar.closeness[{k}]"))
        .collect()
}

/// Whether `text` is a field document (its `format` field).
pub fn is_field(text: &str) -> bool {
    crate::gains::has_format(text, FORMAT)
}

/// The parameters of a document, checked: every one of `RULES`' names and no other, each by its rule.
pub fn parse(text: &str) -> Result<BTreeMap<String, f64>, String> {
    crate::gains::checked_parameters(text, FORMAT, VERSION, "the field", &RULES)
}

/// The course to within half a turn of `a`'s origin: `a` wrapped to [-pi, pi).
pub(crate) fn ssa(a: f64) -> f64 {
    use std::f64::consts::PI;
    (a + PI).rem_euclid(2.0 * PI) - PI
}

pub(crate) fn ray_angle(k: usize, span: f64) -> f64 {
    -0.5 * span + span * k as f64 / (RAYS - 1) as f64
}

/// Unit direction at course `chi` and elevation `upsilon` (positive up) in NED.
fn direction(chi: f64, upsilon: f64) -> [f64; 3] {
    [
        chi.cos() * upsilon.cos(),
        chi.sin() * upsilon.cos(),
        -upsilon.sin(),
    ]
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn norm(a: &[f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

/// The sonar the readings come from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sonar {
    pub range: f64,
    pub span_horizontal: f64,
    pub span_vertical: f64,
    /// Updates every `period` communication points of 0.1 s, from the first.
    pub period: usize,
}

/// One flight's field: the parameters, the pose of the last readings and the remembered way along.
#[derive(Clone, Debug)]
pub struct Field {
    distance: f64,
    repulsion: f64,
    circulation: f64,
    memory: f64,
    sonar: Sonar,
    pose: (f64, f64),
    along: Option<[f64; 3]>,
    /// Steps the field bent the targets on.
    pub active: usize,
}

impl Field {
    pub fn new(parameters: &BTreeMap<String, f64>, sonar: Sonar) -> Field {
        Field {
            distance: parameters["field.distance"],
            repulsion: parameters["field.repulsion"],
            circulation: parameters["field.circulation"],
            memory: parameters["field.memory"],
            sonar,
            pose: (0.0, 0.0),
            along: None,
            active: 0,
        }
    }

    /// The targets (chi_d, upsilon_d) at communication point `k` from the `readings` and the [`POSE`] signals.
    pub fn targets(&mut self, k: usize, readings: &[f64], pose: &[f64; 4]) -> (f64, f64) {
        let [psi, theta, chi_los, upsilon_los] = *pose;
        if k.is_multiple_of(self.sonar.period) {
            self.pose = (psi, theta);
        }
        let s = self.sonar;
        let mut r = [0.0; 3];
        let mut any = false;
        // The rays' angles are needed only for the rows and columns that repel; the cosines are taken per ray so
        // that the Python twin, which loops over the repelling rays alone, takes the same ones.
        for (k, &c) in readings.iter().enumerate() {
            let d = s.range * (1.0 - c);
            if c > 0.0 && d < self.distance {
                let (i, j) = (k % RAYS, k / RAYS);
                let b = direction(
                    self.pose.0 + ray_angle(i, s.span_horizontal),
                    self.pose.1 + ray_angle(j, s.span_vertical),
                );
                let w = (self.distance - d) / self.distance;
                let w = w * w;
                for x in 0..3 {
                    r[x] += w * b[x];
                }
                any = true;
            }
        }
        if !any {
            self.along = None;
            return (chi_los, upsilon_los);
        }
        self.active += 1;
        for x in r.iter_mut() {
            *x /= RAYS as f64;
        }
        let a = direction(chi_los, upsilon_los);
        let n = norm(&r);
        let r_hat = [r[0] / n, r[1] / n, r[2] / n];
        let ar = dot(&a, &r_hat);
        let mut t = [
            a[0] - ar * r_hat[0],
            a[1] - ar * r_hat[1],
            a[2] - ar * r_hat[2],
        ];
        if let Some(p) = self.along {
            for x in 0..3 {
                t[x] = (1.0 - self.memory) * t[x] + self.memory * p[x];
            }
        }
        let mut m = norm(&t);
        if m < 1e-9 {
            // head-on with nothing remembered: starboard of the path's direction
            t = [-chi_los.sin(), chi_los.cos(), 0.0];
            m = 1.0;
        }
        let t_hat = [t[0] / m, t[1] / m, t[2] / m];
        self.along = Some(t_hat);
        let f: [f64; 3] =
            std::array::from_fn(|x| a[x] - self.repulsion * r[x] + self.circulation * n * t_hat[x]);
        let chi = f[1].atan2(f[0]);
        let upsilon = (-f[2]).atan2((f[0] * f[0] + f[1] * f[1]).sqrt());
        (chi_los + ssa(chi - chi_los), upsilon)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn doc(parameters: &str) -> String {
        format!(r#"{{"format": "{FORMAT}", "version": 1, "parameters": {parameters}}}"#)
    }

    const FULL: &str = r#"{"field.distance": 12.0, "field.repulsion": 4.0, "field.circulation": 1.0, "field.memory": 0.5}"#;

    fn field() -> Field {
        let p = parse(&doc(FULL)).unwrap();
        Field::new(
            &p,
            Sonar {
                range: 25.0,
                span_horizontal: 140f64.to_radians(),
                span_vertical: 140f64.to_radians(),
                period: 10,
            },
        )
    }

    /// Readings of one ray (i from port, j from below) at distance `d`.
    fn one_ray(i: usize, j: usize, d: f64) -> Vec<f64> {
        let mut out = vec![0.0; READINGS];
        out[RAYS * j + i] = 1.0 - d / 25.0;
        out
    }

    #[test]
    fn reads_the_field_and_refuses_what_is_not_it() {
        let p = parse(&doc(FULL)).unwrap();
        assert_eq!(p["field.memory"], 0.5);
        assert!(is_field(&doc("{}")) && !is_field(r#"{"format": "auv-fmu-avoidance"}"#));
        for (bad, why) in [
            (
                doc(
                    r#"{"field.distance": 12.0, "field.repulsion": 4.0, "field.circulation": 1.0}"#,
                ),
                "field.memory is missing",
            ),
            (
                doc(FULL.replace("0.5", "1.0").as_str()),
                "field.memory = 1: the memory is a finite number from 0 up to, not including, 1",
            ),
            (
                doc(FULL.replace("12.0", "0.0").as_str()),
                "field.distance = 0: the influence distance is a finite number > 0 (m)",
            ),
            (
                doc(FULL.replace("4.0", "-4.0").as_str()),
                "field.repulsion = -4: the repulsion is a finite number >= 0",
            ),
            (
                doc(&FULL.replace('}', r#", "avoidance.gain": 1.0}"#)),
                "\"avoidance.gain\" is no parameter of the field",
            ),
        ] {
            let e = parse(&bad).unwrap_err();
            assert!(e.contains(why), "{e}");
        }
    }

    #[test]
    fn nothing_near_leaves_the_path_targets_exactly() {
        let mut f = field();
        let far = one_ray(7, 7, 20.0); // beyond the influence distance of 12 m
        assert_eq!(f.targets(0, &far, &[0.3, 0.1, 0.25, -0.05]), (0.25, -0.05));
        assert_eq!(f.active, 0);
    }

    #[test]
    fn an_obstacle_pushes_away_and_the_way_along_is_remembered() {
        let mut f = field();
        // a ray to port of ahead repels to starboard (chi grows); one below repels upward (upsilon grows)
        let (chi, upsilon) = f.targets(0, &one_ray(5, 7, 5.0), &[0.0; 4]);
        assert!(chi > 0.02 && upsilon.abs() < 1e-12, "{chi} {upsilon}");
        let mut f = field();
        let (chi, upsilon) = f.targets(0, &one_ray(7, 5, 5.0), &[0.0; 4]);
        assert!(chi.abs() < 1e-12 && upsilon > 0.02, "{chi} {upsilon}");
        // dead ahead: starboard, and once chosen the side is kept when the obstacle moves slightly to starboard
        let mut f = field();
        let (chi, _) = f.targets(0, &one_ray(7, 7, 5.0), &[0.0; 4]);
        assert!(chi > 0.01, "{chi}");
        let (chi, _) = f.targets(1, &one_ray(8, 7, 5.0), &[0.0; 4]);
        assert!(chi > 0.0, "the memory keeps starboard: {chi}");
        let mut fresh = field();
        let (chi, _) = fresh.targets(0, &one_ray(8, 7, 5.0), &[0.0; 4]);
        assert!(chi < 0.0, "without memory the way is port: {chi}");
    }

    #[test]
    fn the_rays_point_from_the_pose_of_the_readings() {
        // the same reading at a heading of 1 rad: the same bend, turned, until the next update
        let mut f = field();
        let (chi0, _) = f.targets(0, &one_ray(5, 7, 5.0), &[0.0, 0.0, 0.0, 0.0]);
        let mut g = field();
        let (chi1, _) = g.targets(0, &one_ray(5, 7, 5.0), &[1.0, 0.0, 1.0, 0.0]);
        assert!((chi1 - 1.0 - chi0).abs() < 1e-12, "{chi0} {chi1}");
        // between updates the heading moves on, the rays do not
        let (chi2, _) = g.targets(1, &one_ray(5, 7, 5.0), &[1.2, 0.0, 1.0, 0.0]);
        assert!((chi2 - chi1).abs() < 1e-9, "{chi1} {chi2}");
        // at the next update they turn with it
        let (chi3, _) = g.targets(10, &one_ray(5, 7, 5.0), &[1.2, 0.0, 1.0, 0.0]);
        assert!((chi3 - chi2).abs() > 1e-3, "{chi2} {chi3}");
    }
}
