//! The forward-looking sonar (MODEL.md section 11, INTERFACE.md "Obstacles and sonar"): a grid of rays from the
//! vehicle's heading and pitch, each reading its closeness to the first sphere it meets.
//!
//! The sonar intersects each ray with each sphere exactly (the authors march their rays in 1 m steps, which reads up
//! to 1/25 low and misses chords shorter than a step). Before the rays, a sphere wholly beyond the range, or whose
//! angular extent lies wholly outside the fan, is dropped: on a typical scene most spheres cost no ray.

use super::gnc::ssa;
use super::obstacles::Sphere;
use nalgebra::Vector3;
use std::f64::consts::FRAC_PI_2;
use std::ops::Range;

/// Rays per side of the sonar's grid.
pub const RAYS: usize = 15;
/// Readings of one sonar update, row by row (rows from the lowest ray up, columns from port to starboard).
pub const READINGS: usize = RAYS * RAYS;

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
mod tests;
