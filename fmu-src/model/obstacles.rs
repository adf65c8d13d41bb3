//! Spherical obstacles, the forward-looking sonar and the clearance to the obstacles (MODEL.md section 11,
//! INTERFACE.md "Obstacles and sonar").
//!
//! The sonar intersects each ray with each sphere exactly (the authors march their rays in 1 m steps, which reads up
//! to 1/25 low and misses chords shorter than a step). Before the rays, a sphere wholly beyond the range, or whose
//! angular extent lies wholly outside the fan, is dropped: on a typical scene most spheres cost no ray.

use super::gnc::ssa;
use super::path::Path;
use nalgebra::Vector3;
use rand::{Rng, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;
use std::f64::consts::FRAC_PI_2;
use std::fmt;
use std::ops::Range;

/// Rays per side of the sonar's grid.
pub const RAYS: usize = 15;
/// Readings of one sonar update, row by row (rows from the lowest ray up, columns from port to starboard).
pub const READINGS: usize = RAYS * RAYS;
/// The most spheres an instance takes (given and drawn together).
pub const MAX_OBSTACLES: usize = 256;

/// A sphere in NED, metres.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sphere {
    pub centre: Vector3<f64>,
    pub radius: f64,
}

/// Why an `obstacles` string is not a list of spheres: what is wrong and where.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleError(pub String);

impl fmt::Display for ObstacleError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

/// Parses `"x,y,z,r; x,y,z,r; ..."` (whitespace allowed, a trailing `;` tolerated, empty for none): finite numbers,
/// `r > 0`, at most [`MAX_OBSTACLES`] spheres.
pub fn parse(text: &str) -> Result<Vec<Sphere>, ObstacleError> {
    if text.trim().is_empty() {
        return Ok(Vec::new());
    }
    let groups: Vec<&str> = text.split(';').collect();
    let mut spheres = Vec::new();
    for (i, group) in groups.iter().enumerate() {
        if group.trim().is_empty() {
            if i + 1 == groups.len() && i > 0 {
                continue;
            }
            return Err(ObstacleError(format!("sphere {} is empty", i + 1)));
        }
        let values: Vec<&str> = group.split(',').map(str::trim).collect();
        if values.len() != 4 {
            return Err(ObstacleError(format!(
                "sphere {} ({:?}) has {} numbers, expected 4 (x,y,z,r)",
                i + 1,
                group.trim(),
                values.len()
            )));
        }
        let mut v = [0.0; 4];
        for (k, text) in values.iter().enumerate() {
            v[k] = text
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| {
                    ObstacleError(format!(
                        "sphere {}: {:?} is not a finite number",
                        i + 1,
                        text
                    ))
                })?;
        }
        if v[3] <= 0.0 {
            return Err(ObstacleError(format!(
                "sphere {}: radius {:?} is not positive",
                i + 1,
                v[3]
            )));
        }
        spheres.push(Sphere {
            centre: Vector3::new(v[0], v[1], v[2]),
            radius: v[3],
        });
    }
    check_count(spheres.len())?;
    Ok(spheres)
}

/// At most [`MAX_OBSTACLES`] spheres in use.
pub fn check_count(n: usize) -> Result<(), ObstacleError> {
    if n > MAX_OBSTACLES {
        return Err(ObstacleError(format!(
            "{n} spheres, at most {MAX_OBSTACLES} are taken"
        )));
    }
    Ok(())
}

/// The spheres in the `obstacles` grammar, at full precision (shortest round-trip form).
pub fn format(spheres: &[Sphere]) -> String {
    spheres
        .iter()
        .map(|s| {
            format!(
                "{:?},{:?},{:?},{:?}",
                s.centre.x, s.centre.y, s.centre.z, s.radius
            )
        })
        .collect::<Vec<_>>()
        .join("; ")
}

/// Distance from the vehicle's safety sphere (radius `safety` around `p`) to the nearest obstacle surface: negative
/// inside a safety zone, 1e6 with no obstacle.
pub fn clearance(p: &Vector3<f64>, spheres: &[Sphere], safety: f64) -> f64 {
    spheres
        .iter()
        .map(|s| (p - s.centre).norm() - s.radius - safety)
        .fold(1e6, f64::min)
}

/// The drawn levels of `obstacle.level` (MODEL.md section 11), each adding to the one before.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Level {
    None = 0,
    /// A sphere on the path at half its length, one more at a third unless it overlaps.
    Intermediate = 1,
    /// Then on-path spheres at arc lengths U(L/3, 2L/3) until there are 3.
    Proficient = 2,
    /// Then spheres off the path (a path point at U(L/3, 2L/3) plus up to `r + 10` m per axis) until there are 8.
    Advanced = 3,
}

impl Level {
    pub fn from_index(k: i32) -> Option<Level> {
        match k {
            0 => Some(Level::None),
            1 => Some(Level::Intermediate),
            2 => Some(Level::Proficient),
            3 => Some(Level::Advanced),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Level::None => "none",
            Level::Intermediate => "intermediate",
            Level::Proficient => "proficient",
            Level::Advanced => "advanced",
        }
    }
}

/// The drawn spheres' radii, uniform in this range (m).
pub const RADIUS: (f64, f64) = (4.0, 10.0);
/// The gap a drawn sphere keeps to every other sphere and to the path's end, beyond the radii (m).
pub const GAP: f64 = 5.0;
/// An off-path sphere's offset per axis is uniform in `[-(r + OFFSET), r + OFFSET]` (m).
pub const OFFSET: f64 = 10.0;
/// Candidates a level may draw before it reports that it cannot place its spheres.
pub const TRIES: usize = 10_000;

/// The spheres `level` draws on `path` from `seed`, clear of the `given` ones. The stream is a xoshiro256++ seeded
/// with `seed` and moved on by one long jump (2^192 draws), so that a path and obstacles of the same seed draw
/// unrelated numbers. Draws, in order: intermediate, the radius of the sphere at L/2 (redrawn while it overlaps a
/// given sphere), then the radius at L/3; proficient and advanced, per candidate, the arc length, the radius and
/// (advanced) the offsets along x, y and z. A candidate that overlaps is dropped; a level that has not placed its
/// spheres after [`TRIES`] candidates is an error that names it.
pub fn draw(
    level: Level,
    seed: u64,
    path: &Path,
    given: &[Sphere],
) -> Result<Vec<Sphere>, ObstacleError> {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(seed);
    rng.long_jump();
    let length = path.length();
    let end = *path.waypoints().last().expect("a path has waypoints");
    let mut drawn: Vec<Sphere> = Vec::new();
    let clear = |candidate: &Sphere, drawn: &[Sphere]| {
        (candidate.centre - end).norm() > candidate.radius + GAP
            && given
                .iter()
                .chain(drawn)
                .all(|o| (candidate.centre - o.centre).norm() > candidate.radius + o.radius + GAP)
    };
    let radius = |rng: &mut Xoshiro256PlusPlus| rng.gen_range(RADIUS.0..RADIUS.1);
    let failed = |placed: usize, wanted: usize| {
        ObstacleError(format!(
            "obstacle.level = {} ({}): {placed} of {wanted} spheres placed after {TRIES} draws; the path (length {length:.1} m) leaves no room clear of the path's end and of the {} given spheres",
            level as i32,
            level.name(),
            given.len()
        ))
    };
    if level == Level::None {
        return Ok(drawn);
    }
    let middle = path.point_at(0.5 * length);
    let first = (0..TRIES)
        .map(|_| Sphere {
            centre: middle,
            radius: radius(&mut rng),
        })
        .find(|s| clear(s, &drawn))
        .ok_or_else(|| failed(0, 1))?;
    drawn.push(first);
    let third = Sphere {
        centre: path.point_at(length / 3.0),
        radius: radius(&mut rng),
    };
    if clear(&third, &drawn) {
        drawn.push(third);
    }
    let wanted = match level {
        Level::Proficient => 3,
        Level::Advanced => 8,
        _ => return Ok(drawn),
    };
    let mut tries = 0;
    while drawn.len() < wanted {
        if tries == TRIES {
            return Err(failed(drawn.len(), wanted));
        }
        tries += 1;
        // on the path until there are 3; off it from then on (advanced)
        let s = rng.gen_range(length / 3.0..2.0 * length / 3.0);
        let r = radius(&mut rng);
        let mut centre = path.point_at(s);
        if drawn.len() >= 3 {
            let reach = r + OFFSET;
            for k in 0..3 {
                centre[k] += rng.gen_range(-reach..=reach);
            }
        }
        let candidate = Sphere { centre, radius: r };
        if clear(&candidate, &drawn) {
            drawn.push(candidate);
        }
    }
    Ok(drawn)
}

/// The authors' dead end (MODEL.md section 11): spheres of `radius` centred at
/// `(30 + 25 cos a cos b, 25 cos a sin b, -25 sin a)` for `a`, `b` each over 10 evenly spaced angles in [-90, 90]
/// degrees, a cup opening toward the start; the 100 centres hold 82 distinct ones (ten coincide at each pole), and
/// those are returned, in the authors' order of first appearance. Their radius is `25 (20 pi/180) / 2`; the closed
/// dead end's is 5.5 m.
pub fn dead_end(radius: f64) -> Vec<Sphere> {
    let angle = |k: usize| (-90.0 + 20.0 * k as f64).to_radians();
    let mut spheres: Vec<Sphere> = Vec::new();
    for ka in 0..10 {
        for kb in 0..10 {
            let (a, b) = (angle(ka), angle(kb));
            let centre = Vector3::new(
                30.0 + 25.0 * a.cos() * b.cos(),
                25.0 * a.cos() * b.sin(),
                -25.0 * a.sin(),
            );
            if spheres.iter().all(|s| (s.centre - centre).norm() > 1e-9) {
                spheres.push(Sphere { centre, radius });
            }
        }
    }
    spheres
}

/// The radius of the authors' dead-end spheres, `25 (20 pi/180) / 2` (about 4.36 m).
pub fn dead_end_radius() -> f64 {
    25.0 * 20f64.to_radians() / 2.0
}

/// The path of the walls and the dead ends: 100 m north from the origin in two segments.
pub const STRAIGHT_PATH: &str = "0,0,0; 50,0,0; 100,0,0";

/// A sphere of radius 10 m centred on `path` at half its length (`test-sphere` on the test path).
pub fn sphere_at_half(path: &Path) -> Sphere {
    Sphere {
        centre: path.point_at(0.5 * path.length()),
        radius: 10.0,
    }
}

/// The authors' wall across [`STRAIGHT_PATH`] at 50 m: 7 spheres of radius 5 m, 10 m apart, from -30 m to 30 m
/// east (`horizontal`) or from 30 m up to 30 m down (`vertical`, turned upright).
pub fn wall(upright: bool) -> Vec<Sphere> {
    (0..7)
        .map(|k| {
            let offset = -30.0 + 10.0 * k as f64;
            let centre = if upright {
                Vector3::new(50.0, 0.0, offset)
            } else {
                Vector3::new(50.0, offset, 0.0)
            };
            Sphere {
                centre,
                radius: 5.0,
            }
        })
        .collect()
}

/// The fixed scenarios of the `colav` suite (configs/scenarios.toml): `(name, path, spheres)`, the path `None`
/// for the FMU's test path.
pub fn fixed_scenes() -> Vec<(&'static str, Option<&'static str>, Vec<Sphere>)> {
    let test = Path::test_path();
    vec![
        ("test-sphere", None, vec![sphere_at_half(&test)]),
        ("test-sphere-current", None, vec![sphere_at_half(&test)]),
        ("horizontal", Some(STRAIGHT_PATH), wall(false)),
        ("vertical", Some(STRAIGHT_PATH), wall(true)),
        ("deadend", Some(STRAIGHT_PATH), dead_end(dead_end_radius())),
        ("deadend-closed", Some(STRAIGHT_PATH), dead_end(5.5)),
    ]
}

/// Everything about the obstacles fixed for a run (INTERFACE.md "Obstacles and sonar").
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ObstacleConfig {
    /// The explicit spheres (`obstacles`).
    pub given: Vec<Sphere>,
    /// Spheres drawn on the path by section 11's rules, clear of the given ones, added to them.
    pub level: Level,
    pub seed: u64,
    pub sonar: Sonar,
    /// The readings are computed at the start and then every `period` controller ticks.
    pub period: u64,
    pub safety_radius: f64,
}

impl Default for ObstacleConfig {
    fn default() -> Self {
        ObstacleConfig {
            given: Vec::new(),
            level: Level::None,
            seed: 0,
            sonar: Sonar::default(),
            period: 10,
            safety_radius: 1.0,
        }
    }
}

impl ObstacleConfig {
    pub fn validate(&self) -> Result<(), String> {
        let s = &self.sonar;
        if !(s.range.is_finite() && s.range > 0.0) {
            return Err(format!(
                "sonar.range must be positive and finite, got {}",
                s.range
            ));
        }
        for (name, span) in [
            ("sonar.span_horizontal", s.span_horizontal),
            ("sonar.span_vertical", s.span_vertical),
        ] {
            if !(span.is_finite() && span > 0.0 && span <= std::f64::consts::TAU) {
                return Err(format!("{name} must lie in (0, 2 pi], got {span}"));
            }
        }
        if self.period < 1 {
            return Err(format!(
                "sonar.period must be at least 1, got {}",
                self.period
            ));
        }
        if !(self.safety_radius.is_finite() && self.safety_radius >= 0.0) {
            return Err(format!(
                "collision.safety_radius must be finite and not negative, got {}",
                self.safety_radius
            ));
        }
        Ok(())
    }

    /// Every sphere in use on `path`: the given ones, then the drawn ones; at most [`MAX_OBSTACLES`].
    pub fn spheres(&self, path: &Path) -> Result<Vec<Sphere>, ObstacleError> {
        let mut spheres = self.given.clone();
        spheres.extend(draw(self.level, self.seed, path, &self.given)?);
        check_count(spheres.len())?;
        Ok(spheres)
    }
}

/// The sonar's readings as last computed, and the pose they were taken at.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Readings {
    #[serde(with = "grid")]
    pub closeness: [f64; READINGS],
    pub psi: f64,
    pub theta: f64,
}

impl Default for Readings {
    fn default() -> Self {
        Readings {
            closeness: [0.0; READINGS],
            psi: 0.0,
            theta: 0.0,
        }
    }
}

/// serde for the 225 readings (serde's own arrays stop at 32 entries): a sequence of exactly [`READINGS`].
mod grid {
    use super::READINGS;
    use serde::{Deserialize, Deserializer, Serializer};

    pub fn serialize<S: Serializer>(grid: &[f64; READINGS], s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(grid.iter())
    }

    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<[f64; READINGS], D::Error> {
        let v = Vec::<f64>::deserialize(d)?;
        let n = v.len();
        v.try_into().map_err(|_| {
            serde::de::Error::custom(format!("{n} sonar readings, {READINGS} expected"))
        })
    }
}

/// The collision outputs since reset (INTERFACE.md): whether the vehicle has been within a safety zone, how many
/// times it entered their union (starting inside counts one), the clearance now and the least one. The caller
/// updates it at the end of every internal integration step.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Collisions {
    pub occurred: bool,
    pub count: u32,
    pub inside: bool,
    pub clearance: f64,
    pub clearance_min: f64,
}

impl Collisions {
    /// At the initial pose, with its clearance.
    pub fn start(clearance: f64) -> Collisions {
        let inside = clearance <= 0.0;
        Collisions {
            occurred: inside,
            count: u32::from(inside),
            inside,
            clearance,
            clearance_min: clearance,
        }
    }

    /// After an internal step that ended at this clearance.
    pub fn update(&mut self, clearance: f64) {
        let inside = clearance <= 0.0;
        if inside && !self.inside {
            self.count += 1;
        }
        self.occurred |= inside;
        self.inside = inside;
        self.clearance = clearance;
        self.clearance_min = self.clearance_min.min(clearance);
    }
}

/// The forward-looking sonar: [`RAYS`] x [`RAYS`] rays evenly spaced over the two spans, centred on the vehicle's
/// heading and pitch (no roll), up to `range`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Sonar {
    pub range: f64,
    pub span_horizontal: f64,
    pub span_vertical: f64,
}

impl Default for Sonar {
    fn default() -> Self {
        let span = 140f64.to_radians();
        Sonar {
            range: 25.0,
            span_horizontal: span,
            span_vertical: span,
        }
    }
}

/// The angle of ray `k` of [`RAYS`] over `span`, from `-span/2` to `span/2`.
pub fn ray_angle(k: usize, span: f64) -> f64 {
    -0.5 * span + span * k as f64 / (RAYS - 1) as f64
}

/// Unit direction of a ray at azimuth `alpha` and elevation `beta` (positive up) in NED.
pub fn direction(alpha: f64, beta: f64) -> Vector3<f64> {
    Vector3::new(
        alpha.cos() * beta.cos(),
        alpha.sin() * beta.cos(),
        -beta.sin(),
    )
}

/// Distance along the unit ray `d` from `p` to the first point of `s`: 0 inside, None for a miss.
pub fn hit(p: &Vector3<f64>, d: &Vector3<f64>, s: &Sphere) -> Option<f64> {
    let oc = p - s.centre;
    let c = oc.norm_squared() - s.radius * s.radius;
    if c <= 0.0 {
        return Some(0.0);
    }
    let b = d.dot(&oc);
    let disc = b * b - c;
    if b >= 0.0 || disc < 0.0 {
        return None; // outside and moving away, or the line passes it by
    }
    Some(-b - disc.sqrt())
}

impl Sonar {
    /// The closeness of every ray from `p` with heading `psi` and pitch `theta`: `1 - d/range` to the first
    /// sphere hit within range (1 inside a sphere), 0 for none, at index `RAYS * j + i` (row j from the lowest ray,
    /// column i from port). Each sphere is tried only on the rays of its angular box (`rays_of`); the number of
    /// ray-sphere tests made is returned (the brute force makes 225 per sphere).
    pub fn read(
        &self,
        p: &Vector3<f64>,
        psi: f64,
        theta: f64,
        spheres: &[Sphere],
        out: &mut [f64; READINGS],
    ) -> usize {
        let mut nearest = [f64::INFINITY; READINGS];
        let mut directions: Option<[Vector3<f64>; READINGS]> = None;
        let mut tests = 0;
        for s in spheres {
            let Some((columns, rows)) = self.rays_of(p, psi, theta, s) else {
                continue;
            };
            let d = directions.get_or_insert_with(|| self.directions(psi, theta));
            tests += rows.len() * columns.len();
            for j in rows {
                for i in columns.clone() {
                    let k = RAYS * j + i;
                    if let Some(t) = hit(p, &d[k], s) {
                        nearest[k] = nearest[k].min(t);
                    }
                }
            }
        }
        for (o, t) in out.iter_mut().zip(nearest) {
            *o = if t <= self.range {
                (1.0 - t / self.range).clamp(0.0, 1.0)
            } else {
                0.0
            };
        }
        tests
    }

    /// The unit direction of every ray, at index `RAYS * j + i`: [`direction`]'s products, from one sine and cosine
    /// per row and per column.
    fn directions(&self, psi: f64, theta: f64) -> [Vector3<f64>; READINGS] {
        let trig = |base: f64, span: f64| {
            let mut t = [(0.0, 0.0); RAYS];
            for (k, v) in t.iter_mut().enumerate() {
                *v = (base + ray_angle(k, span)).sin_cos();
            }
            t
        };
        let (columns, rows) = (
            trig(psi, self.span_horizontal),
            trig(theta, self.span_vertical),
        );
        let mut d = [Vector3::zeros(); READINGS];
        for (j, (sin_b, cos_b)) in rows.iter().enumerate() {
            for (i, (sin_a, cos_a)) in columns.iter().enumerate() {
                d[RAYS * j + i] = Vector3::new(cos_a * cos_b, sin_a * cos_b, -sin_b);
            }
        }
        d
    }

    /// The columns and rows of the rays that can reach `s` within range, or None for none: a sphere wholly
    /// beyond the range, or (when the fan's elevations stay within +-90 degrees, so that they are the rays' true
    /// elevations) whose angular extent lies wholly outside the fan, costs no ray. A ray hits the sphere only if it
    /// is within the sphere's angular radius `rho` of its centre's direction: its elevation within `rho` of the
    /// centre's, and (unless the cap holds a pole) its azimuth within `asin(sin rho / cos elevation)`.
    /// Conservative: a ray of the box may still miss.
    fn rays_of(
        &self,
        p: &Vector3<f64>,
        psi: f64,
        theta: f64,
        s: &Sphere,
    ) -> Option<(Range<usize>, Range<usize>)> {
        const ALL: Range<usize> = 0..RAYS;
        let rel = s.centre - p;
        let dist = rel.norm();
        if dist - s.radius > self.range {
            return None;
        }
        let (half_h, half_v) = (0.5 * self.span_horizontal, 0.5 * self.span_vertical);
        if dist <= s.radius || theta.abs() + half_v >= FRAC_PI_2 {
            return Some((ALL, ALL)); // inside (every ray reads 1), or a fan that looks over a pole
        }
        let rho = (s.radius / dist).asin();
        let elevation = (-rel.z).atan2(rel.x.hypot(rel.y));
        let rows = self.span(
            elevation - rho - theta,
            elevation + rho - theta,
            self.span_vertical,
        )?;
        if elevation.abs() + rho >= FRAC_PI_2 {
            return Some((ALL, rows));
        }
        let width = (rho.sin() / elevation.cos()).min(1.0).asin();
        if width + half_h >= std::f64::consts::PI {
            return Some((ALL, rows));
        }
        let off = ssa(rel.y.atan2(rel.x) - psi);
        let columns = self.span(off - width, off + width, self.span_horizontal)?;
        Some((columns, rows))
    }

    /// The rays `k` of a side whose angle `ray_angle(k, span)` may lie in [lo, hi] (a margin of 1e-9 of a ray's
    /// spacing), or None.
    fn span(&self, lo: f64, hi: f64, span: f64) -> Option<Range<usize>> {
        let scale = (RAYS - 1) as f64 / span;
        let first = ((lo + 0.5 * span) * scale - 1e-9).ceil().max(0.0);
        let last = ((hi + 0.5 * span) * scale + 1e-9)
            .floor()
            .min((RAYS - 1) as f64);
        (first <= last).then(|| first as usize..last as usize + 1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(p: Vector3<f64>, psi: f64, theta: f64, spheres: &[Sphere]) -> [f64; READINGS] {
        let mut out = [0.0; READINGS];
        Sonar::default().read(&p, psi, theta, spheres, &mut out);
        out
    }

    /// Every ray against every sphere, no culling: what the culled read must equal.
    fn brute(p: Vector3<f64>, psi: f64, theta: f64, spheres: &[Sphere]) -> [f64; READINGS] {
        let sonar = Sonar::default();
        let mut out = [0.0f64; READINGS];
        for j in 0..RAYS {
            for i in 0..RAYS {
                let d = direction(
                    psi + ray_angle(i, sonar.span_horizontal),
                    theta + ray_angle(j, sonar.span_vertical),
                );
                for s in spheres {
                    if let Some(t) = hit(&p, &d, s) {
                        if t <= sonar.range {
                            out[RAYS * j + i] = out[RAYS * j + i].max(1.0 - t / sonar.range);
                        }
                    }
                }
            }
        }
        out
    }

    fn sphere(x: f64, y: f64, z: f64, r: f64) -> Sphere {
        Sphere {
            centre: Vector3::new(x, y, z),
            radius: r,
        }
    }

    /// 1 to `most - 1` spheres centred within `extent` of the origin per axis, radii in `radii`.
    fn scene(
        rng: &mut Xoshiro256PlusPlus,
        most: usize,
        extent: f64,
        radii: Range<f64>,
    ) -> Vec<Sphere> {
        (0..rng.gen_range(1..most))
            .map(|_| {
                let mut c = || rng.gen_range(-extent..extent);
                let centre = Vector3::new(c(), c(), c());
                Sphere {
                    centre,
                    radius: rng.gen_range(radii.clone()),
                }
            })
            .collect()
    }

    const CENTRE: usize = RAYS * 7 + 7;

    #[test]
    fn a_sphere_dead_ahead_reads_one_minus_its_distance_over_the_range_in_the_centre_ray() {
        for d in [0.5, 3.0, 12.5, 24.0] {
            let out = read(
                Vector3::zeros(),
                0.0,
                0.0,
                &[sphere(d + 2.0, 0.0, 0.0, 2.0)],
            );
            assert!(
                (out[CENTRE] - (1.0 - d / 25.0)).abs() < 1e-12,
                "{d}: {}",
                out[CENTRE]
            );
        }
        // beyond the range: nothing
        assert!(
            read(Vector3::zeros(), 0.0, 0.0, &[sphere(28.0, 0.0, 0.0, 2.0)])
                .iter()
                .all(|c| *c == 0.0)
        );
        // inside a sphere: every ray reads 1
        assert!(
            read(Vector3::zeros(), 0.3, 0.1, &[sphere(1.0, 1.0, 0.0, 3.0)])
                .iter()
                .all(|c| *c == 1.0)
        );
        // behind the vehicle: nothing
        assert!(
            read(Vector3::zeros(), 0.0, 0.0, &[sphere(-8.0, 0.0, 0.0, 2.0)])
                .iter()
                .all(|c| *c == 0.0)
        );
    }

    /// (mean row, mean column) of the returns, weighted by closeness.
    fn centroid(out: &[f64; READINGS]) -> (f64, f64) {
        let (mut w, mut row, mut col) = (0.0, 0.0, 0.0);
        for (k, c) in out.iter().enumerate() {
            w += c;
            row += c * (k / RAYS) as f64;
            col += c * (k % RAYS) as f64;
        }
        assert!(w > 0.0, "no return");
        (row / w, col / w)
    }

    #[test]
    fn pitching_up_moves_returns_to_lower_rows_and_turning_to_starboard_to_port_columns() {
        let scene = [sphere(15.0, 0.0, 0.0, 3.0)];
        let (row0, col0) = centroid(&read(Vector3::zeros(), 0.0, 0.0, &scene));
        assert!((row0 - 7.0).abs() < 1e-9 && (col0 - 7.0).abs() < 1e-9);
        let (row_up, _) = centroid(&read(Vector3::zeros(), 0.0, 0.3, &scene));
        assert!(row_up < row0 - 1.0, "{row_up}");
        let (_, col_starboard) = centroid(&read(Vector3::zeros(), 0.3, 0.0, &scene));
        assert!(col_starboard < col0 - 1.0, "{col_starboard}");
        // a sphere above the vehicle (z negative, NED) is seen in the upper rows, one to starboard in the right columns
        let (row_above, _) = centroid(&read(
            Vector3::zeros(),
            0.0,
            0.0,
            &[sphere(12.0, 0.0, -8.0, 3.0)],
        ));
        assert!(row_above > 9.0, "{row_above}");
        let (_, col_right) = centroid(&read(
            Vector3::zeros(),
            0.0,
            0.0,
            &[sphere(12.0, 8.0, 0.0, 3.0)],
        ));
        assert!(col_right > 9.0, "{col_right}");
    }

    #[test]
    fn the_culled_read_equals_every_ray_against_every_sphere_on_random_scenes() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(7);
        let (mut returns, mut tests, mut brute_tests) = (0, 0, 0);
        for _ in 0..400 {
            let p = Vector3::new(
                rng.gen_range(-5.0..5.0),
                rng.gen_range(-5.0..5.0),
                rng.gen_range(-5.0..5.0),
            );
            let psi = rng.gen_range(-4.0..4.0);
            let theta = rng.gen_range(-1.4..1.4); // beyond the culling's +-20 degrees too
            let scene = scene(&mut rng, 12, 40.0, 0.3..10.0);
            let (got, want) = (read(p, psi, theta, &scene), brute(p, psi, theta, &scene));
            assert_eq!(got, want);
            let mut out = [0.0; READINGS];
            tests += Sonar::default().read(&p, psi, theta, &scene, &mut out);
            brute_tests += READINGS * scene.len();
            returns += got.iter().filter(|c| **c > 0.0).count();
        }
        assert!(returns > 1000, "{returns}");
        assert!(
            tests * 5 < brute_tests,
            "{tests} of {brute_tests} ray-sphere tests"
        );
    }

    /// Every rule of section 11 over many paths and seeds, with and without given spheres.
    #[test]
    fn drawn_levels_obey_every_rule() {
        let mut counts = [[0usize; 9]; 4]; // [level][spheres drawn]
        for seed in 0..300u64 {
            let path = Path::random_colav(seed, 7);
            let (length, end) = (path.length(), *path.waypoints().last().unwrap());
            let given = if seed % 3 == 0 {
                vec![sphere(end.x - 30.0, end.y, end.z, 3.0)]
            } else {
                vec![]
            };
            let mut previous: Vec<Sphere> = vec![];
            for level in [
                Level::None,
                Level::Intermediate,
                Level::Proficient,
                Level::Advanced,
            ] {
                let drawn = draw(level, seed, &path, &given).unwrap();
                assert_eq!(
                    drawn,
                    draw(level, seed, &path, &given).unwrap(),
                    "reproducible"
                );
                counts[level as usize][drawn.len()] += 1;
                // each level adds to the one before (the same stream: the same first spheres)
                assert_eq!(
                    drawn[..previous.len()],
                    previous[..],
                    "seed {seed} {level:?}"
                );
                match level {
                    Level::None => assert!(drawn.is_empty()),
                    Level::Intermediate => assert!((1..=2).contains(&drawn.len())),
                    Level::Proficient => assert_eq!(drawn.len(), 3),
                    Level::Advanced => assert_eq!(drawn.len(), 8),
                }
                for (k, s) in drawn.iter().enumerate() {
                    assert!(s.radius >= RADIUS.0 && s.radius < RADIUS.1);
                    assert!((s.centre - end).norm() > s.radius + GAP);
                    for o in given.iter().chain(&drawn[..k]) {
                        assert!((s.centre - o.centre).norm() > s.radius + o.radius + GAP);
                    }
                    let on = path.closest(&s.centre);
                    let off = s.centre - path.point_at(on.s);
                    if k == 0 {
                        assert!((s.centre - path.point_at(0.5 * length)).norm() < 1e-9);
                    } else if k < 3 {
                        assert!(off.norm() < 1e-9, "on the path");
                        assert!(on.s >= length / 3.0 - 1e-9 && on.s <= 2.0 * length / 3.0 + 1e-9);
                    } else {
                        // within r + 10 per axis of some path point of the middle third: of its own, at least
                        // within sqrt(3) (r + 10) of the path
                        assert!(off.norm() <= 3f64.sqrt() * (s.radius + OFFSET) + 1e-9);
                    }
                }
                previous = drawn;
            }
        }
        // on 300 m paths the spheres at L/2 and L/3 never overlap: intermediate is always 2
        assert_eq!(counts[1][2], 300, "{counts:?}");
        // the second one is dropped when it would overlap a given sphere
        let path = Path::random_colav(2, 7);
        let near = [Sphere {
            centre: path.point_at(path.length() / 3.0) + Vector3::new(0.0, 3.0, 0.0),
            radius: 1.0,
        }];
        assert_eq!(draw(Level::Intermediate, 2, &path, &near).unwrap().len(), 1);
        // a path whose middle is taken by a given sphere: the level says it cannot place its spheres
        let path = Path::random_colav(1, 7);
        let blocked = [Sphere {
            centre: path.point_at(0.5 * path.length()),
            radius: 200.0,
        }];
        let err = draw(Level::Proficient, 1, &path, &blocked).unwrap_err().0;
        assert!(
            err.starts_with("obstacle.level = 2 (proficient): 0 of 1 spheres placed"),
            "{err}"
        );
        // the stream is not the path's: the same seed draws other numbers
        let mut path_rng = Xoshiro256PlusPlus::seed_from_u64(5);
        let first_path_draw: f64 = path_rng.gen_range(RADIUS.0..RADIUS.1);
        let spheres = draw(Level::Intermediate, 5, &Path::random_colav(5, 7), &[]).unwrap();
        assert_ne!(spheres[0].radius, first_path_draw);
    }

    #[test]
    fn the_colav_paths_are_50_m_segments_within_45_degrees() {
        for seed in 0..100 {
            let path = Path::random_colav(seed, 7);
            assert_eq!(path.segments(), 6);
            assert!((path.length() - 300.0).abs() < 1e-9);
            for k in 0..6 {
                assert!(path.azimuth(k).abs() <= std::f64::consts::FRAC_PI_4 + 1e-12);
                assert!(path.elevation(k).abs() <= std::f64::consts::FRAC_PI_4 + 1e-12);
            }
        }
        let path = Path::test_path();
        assert_eq!(path.point_at(0.0), path.waypoints()[0]);
        assert!((path.point_at(path.length()) - path.waypoints()[4]).norm() < 1e-9);
        assert!((path.closest(&path.point_at(70.0)).s - 70.0).abs() < 1e-9);
    }

    #[test]
    fn the_dead_end_is_a_cup_of_82_spheres_opening_toward_the_start() {
        let cup = dead_end(dead_end_radius());
        assert_eq!(cup.len(), 82);
        assert!((dead_end_radius() - 4.3633).abs() < 1e-4);
        for s in &cup {
            assert!(((s.centre - Vector3::new(30.0, 0.0, 0.0)).norm() - 25.0).abs() < 1e-9);
            assert!(s.centre.x >= 30.0 - 1e-9, "the open side faces the start");
        }
        // from inside the closed cup, looking at its bottom: most rays return, but the centre ray leaves through
        // the gap on the axis, 6.1 m from the four nearest centres (the 0.6 m left by the 5.5 m spheres)
        let mut out = [0.0; READINGS];
        let closed = dead_end(5.5);
        let p = Vector3::new(25.0, 0.0, 0.0);
        Sonar::default().read(&p, 0.0, 0.0, &closed, &mut out);
        let returns = out.iter().filter(|c| **c > 0.0).count();
        assert!(returns > 150, "{returns}");
        assert_eq!(out[RAYS * 7 + 7], 0.0);
        let axis = Vector3::new(55.0, 0.0, 0.0);
        let gap = closed
            .iter()
            .map(|s| (s.centre - axis).norm())
            .fold(f64::INFINITY, f64::min);
        assert!((gap - 6.1).abs() < 0.05, "{gap}");
    }

    #[test]
    fn collisions_latch_count_entries_and_keep_the_least_clearance() {
        let mut c = Collisions::start(2.0);
        assert!(!c.occurred && c.count == 0);
        for (clearance, occurred, count) in [
            (0.5, false, 0),
            (0.0, true, 1), // touching the safety sphere is a collision
            (-0.3, true, 1),
            (0.4, true, 1), // out again: it latches
            (-0.1, true, 2),
        ] {
            c.update(clearance);
            assert_eq!(
                (c.occurred, c.count, c.clearance),
                (occurred, count, clearance)
            );
        }
        assert_eq!(c.clearance_min, -0.3);
        let inside = Collisions::start(-1.0);
        assert!(inside.occurred && inside.count == 1 && inside.clearance_min == -1.0);
    }

    /// The authors' sonar: each ray marched in steps of `step` metres up to the range, the first sample inside a
    /// sphere read as `1 - t/range`.
    fn march(
        p: Vector3<f64>,
        psi: f64,
        theta: f64,
        spheres: &[Sphere],
        step: f64,
    ) -> [f64; READINGS] {
        let sonar = Sonar::default();
        let mut out = [0.0f64; READINGS];
        let samples = (sonar.range / step).round() as usize;
        for j in 0..RAYS {
            for i in 0..RAYS {
                let d = direction(
                    psi + ray_angle(i, sonar.span_horizontal),
                    theta + ray_angle(j, sonar.span_vertical),
                );
                let first = (0..=samples).map(|k| k as f64 * step).find(|t| {
                    let q = p + d * *t;
                    spheres.iter().any(|s| (q - s.centre).norm() <= s.radius)
                });
                if let Some(t) = first {
                    out[RAYS * j + i] = 1.0 - t / sonar.range;
                }
            }
        }
        out
    }

    #[test]
    fn the_authors_march_reads_at_most_one_step_lower_and_a_fine_march_agrees() {
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(11);
        let (mut hits, mut misses) = (0, 0);
        for _ in 0..100 {
            let p = Vector3::new(
                rng.gen_range(-3.0..3.0),
                rng.gen_range(-3.0..3.0),
                rng.gen_range(-3.0..3.0),
            );
            let (psi, theta) = (rng.gen_range(-3.0..3.0), rng.gen_range(-0.5..0.5));
            let scene = scene(&mut rng, 6, 25.0, 2.0..8.0);
            let exact = read(p, psi, theta, &scene);
            let coarse = march(p, psi, theta, &scene, 1.0);
            let fine = march(p, psi, theta, &scene, 0.01);
            for k in 0..READINGS {
                if coarse[k] > 0.0 && coarse[k] < 1.0 {
                    // the march's first sample inside lies at most one step past the surface the exact ray meets,
                    // unless the nearest chord is shorter than a step (then a later sphere's, further on)
                    let gap = exact[k] - coarse[k];
                    assert!(
                        gap >= -1e-12,
                        "the march cannot read nearer than the surface: {gap}"
                    );
                    if gap <= 1.0 / 25.0 + 1e-12 {
                        hits += 1;
                    } else {
                        assert!(
                            (exact[k] - fine[k]).abs() <= 0.01 / 25.0 + 1e-12,
                            "a grazing chord missed"
                        );
                    }
                } else if coarse[k] == 0.0 {
                    misses += 1;
                    // where the 1 m march misses, the exact ray either misses or grazes a chord a 0.01 m march finds
                    assert!(
                        (exact[k] - fine[k]).abs() <= 0.01 / 25.0 + 1e-12,
                        "ray {k}: {} {}",
                        exact[k],
                        fine[k]
                    );
                }
            }
        }
        assert!(hits > 500 && misses > 500, "{hits} {misses}");
    }

    #[test]
    fn clearance_is_the_gap_between_the_safety_sphere_and_the_nearest_surface() {
        let scene = [sphere(10.0, 0.0, 0.0, 4.0), sphere(0.0, -20.0, 0.0, 1.0)];
        assert!((clearance(&Vector3::zeros(), &scene, 1.0) - 5.0).abs() < 1e-12);
        assert!((clearance(&Vector3::new(6.5, 0.0, 0.0), &scene, 1.0) + 1.5).abs() < 1e-12);
        assert_eq!(clearance(&Vector3::zeros(), &[], 1.0), 1e6);
    }

    #[test]
    fn parse_reports_what_is_wrong_and_where_and_format_round_trips() {
        let cases = [
            ("1,2,3", "sphere 1 (\"1,2,3\") has 3 numbers, expected 4"),
            ("1,2,3,4;;", "sphere 2 is empty"),
            ("1,2,3,4; 1,x,3,4", "sphere 2: \"x\" is not a finite number"),
            ("1,2,3,inf", "sphere 1: \"inf\" is not a finite number"),
            ("1,2,3,0", "sphere 1: radius 0.0 is not positive"),
            ("1,2,3,-2", "sphere 1: radius -2.0 is not positive"),
        ];
        for (text, message) in cases {
            let err = parse(text).unwrap_err().0;
            assert!(err.starts_with(message), "{text}: {err}");
        }
        assert_eq!(parse("  ").unwrap(), vec![]);
        let text = "0.1,-2,3,4.25; 50,1e-3,0,5;";
        let spheres = parse(text).unwrap();
        assert_eq!(spheres.len(), 2);
        assert_eq!(parse(&format(&spheres)).unwrap(), spheres);
        let many = vec!["0,0,0,1"; MAX_OBSTACLES + 1].join(";");
        assert!(parse(&many).unwrap_err().0.contains("at most 256"));
        assert_eq!(
            parse(&vec!["0,0,0,1"; MAX_OBSTACLES].join(";"))
                .unwrap()
                .len(),
            256
        );
    }
}
