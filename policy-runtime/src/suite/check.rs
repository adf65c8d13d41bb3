//! The rules of a suite beyond its schema: positive scales, disjoint splits with enough seeds, and per condition
//! one rule for each of its path, start, obstacles and current.

use super::kinds::{CurrentKind, Obstacles, PathKind, StartKind};
use super::schema::{Condition, Suite, SPLITS};

impl Suite {
    /// Every rule; the message names the split or the condition.
    pub(super) fn check(&self) -> Result<(), String> {
        self.check_scales()?;
        self.check_splits()?;
        if self.conditions.is_empty() {
            return Err("no condition".into());
        }
        for (i, c) in self.conditions.iter().enumerate() {
            let at = format!("condition {:?}", c.name);
            if self.conditions[..i].iter().any(|d| d.name == c.name) {
                return Err(format!("{at} is defined twice"));
            }
            check_path(c)
                .and_then(|()| check_start(c))
                .and_then(|()| check_obstacles(c))
                .and_then(|()| check_current(c))
                .map_err(|e| format!("{at}: {e}"))?;
        }
        Ok(())
    }

    fn check_scales(&self) -> Result<(), String> {
        let positive = |x: f64| x.is_finite() && x > 0.0;
        let radius_ok = self.start_radius.is_finite() && self.start_radius.is_sign_positive();
        if !(positive(self.step) && positive(self.cap_factor) && radius_ok) {
            return Err("step and cap_factor must be positive, start_radius not negative".into());
        }
        if self.goal_radius.is_some_and(|r| !positive(r)) {
            return Err("goal_radius must be positive".into());
        }
        Ok(())
    }

    fn check_splits(&self) -> Result<(), String> {
        for s in SPLITS {
            let split = self
                .splits
                .get(s)
                .ok_or_else(|| format!("no split {s:?} in [splits]"))?;
            if split.first < 0 || split.last > i64::from(i32::MAX) || split.first > split.last {
                return Err(format!(
                    "split {s:?}: [first, last] must lie in [0, 2^31 - 1] with first <= last"
                ));
            }
            match (s, split.count) {
                ("train", _) => {}
                (_, None) => return Err(format!("split {s:?} has no count")),
                (_, Some(n)) if 2 * n as i64 > split.last - split.first + 1 => {
                    return Err(format!(
                        "split {s:?}: {n} scenarios need {} seeds, the range has {}",
                        2 * n,
                        split.last - split.first + 1
                    ))
                }
                _ => {}
            }
        }
        if let Some(unknown) = self.splits.keys().find(|k| !SPLITS.contains(&k.as_str())) {
            return Err(format!(
                "unknown split {unknown:?}; splits: train, validation, test"
            ));
        }
        let mut splits: Vec<_> = self.splits.iter().collect();
        splits.sort_by_key(|(_, s)| s.first);
        for w in splits.windows(2) {
            if w[0].1.last >= w[1].1.first {
                return Err(format!("splits {:?} and {:?} overlap", w[0].0, w[1].0));
            }
        }
        Ok(())
    }
}

fn check_path(c: &Condition) -> Result<(), String> {
    match (c.path, c.n_waypoints, &c.waypoints) {
        (PathKind::Test, None, None) => Ok(()),
        (PathKind::Test, _, _) => Err("the test path takes no n_waypoints and no waypoints".into()),
        (PathKind::Given, None, Some(w)) if !w.trim().is_empty() => Ok(()),
        (PathKind::Given, _, _) => {
            Err("a given path needs waypoints and takes no n_waypoints".into())
        }
        (PathKind::Random | PathKind::Colav, Some(n), None) if (2..=1000).contains(&n) => Ok(()),
        (PathKind::Random | PathKind::Colav, _, _) => Err(format!(
            "a {} path needs n_waypoints in 2..=1000 and takes no waypoints",
            c.path.name()
        )),
    }
}

fn check_start(c: &Condition) -> Result<(), String> {
    let drawn = c.path.drawn();
    if let Some(r) = c.start_radius {
        if !(r.is_finite() && r >= 0.0 && drawn) {
            return Err("start_radius must be >= 0, on a random or colav path (the test and given paths start on their first waypoint)".into());
        }
    }
    match c.start {
        None | Some(StartKind::Ball) => Ok(()),
        Some(StartKind::Colav) if drawn && c.start_radius.is_none() => Ok(()),
        Some(StartKind::Colav) => Err(
            "start \"colav\" belongs to a random or colav path and takes no start_radius".into(),
        ),
    }
}

/// A drawn level is an item of the FMU's `obstacle.level`, which the expansion reads from the FMU's model
/// description; here only what needs no FMU.
fn check_obstacles(c: &Condition) -> Result<(), String> {
    match c.obstacles()? {
        Obstacles::Drawn { level } if level.trim().is_empty() || level == "none" => Err(format!(
            "obstacle_level {level:?} draws nothing (leave it out for none)"
        )),
        Obstacles::Given { spheres } if spheres.trim().is_empty() => {
            Err("obstacles is empty (leave it out for none)".into())
        }
        _ => Ok(()),
    }
}

fn check_current(c: &Condition) -> Result<(), String> {
    match (c.current, c.current_speed) {
        (CurrentKind::Constant, Some(v)) if v.is_finite() && v >= 0.0 => Ok(()),
        (CurrentKind::Constant, _) => Err("a constant current needs current_speed >= 0".into()),
        (_, Some(_)) => Err("current_speed belongs to a constant current".into()),
        (_, None) => Ok(()),
    }
}
