//! SplitMix64 (Steele, Lea and Flood, 2014): the one random number generator of the scenario expansion and the
//! bootstrap. It is tiny, fully specified and has no dependency, so the expansion of a scenario is the same on
//! any machine and in any language that wants to check it (`configs/scenarios.toml` documents the draws).

#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A stream keyed by a seed and a tag, so that the streams of one seed for different purposes differ.
    pub fn new(seed: u64, tag: &str) -> SplitMix64 {
        // FNV-1a of the tag, mixed into the seed.
        let mut h: u64 = 0xcbf2_9ce4_8422_2325;
        for b in tag.bytes() {
            h = (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3);
        }
        SplitMix64 { state: seed ^ h }
    }

    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1), 53 bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in 0..n (n > 0), by Lemire's multiply-shift (bias below 2^-32 for the n used here).
    pub fn below(&mut self, n: usize) -> usize {
        ((u128::from(self.next_u64()) * n as u128) >> 64) as usize
    }

    /// A standard normal, by Box-Muller from two uniforms (the cosine branch; the sine one is dropped, so that a
    /// draw is always two uniforms).
    pub fn normal(&mut self) -> f64 {
        let (u1, u2) = (1.0 - self.uniform(), self.uniform());
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// A point uniform in the unit ball, by rejection in the cube [-1, 1)^3.
    pub fn in_unit_ball(&mut self) -> [f64; 3] {
        loop {
            let p = [
                2.0 * self.uniform() - 1.0,
                2.0 * self.uniform() - 1.0,
                2.0 * self.uniform() - 1.0,
            ];
            if p.iter().map(|x| x * x).sum::<f64>() <= 1.0 {
                return p;
            }
        }
    }

    /// A direction uniform on the unit sphere: a point of the ball, normalized (points too close to the centre
    /// are drawn again).
    pub fn on_unit_sphere(&mut self) -> [f64; 3] {
        loop {
            let p = self.in_unit_ball();
            let r = p.iter().map(|x| x * x).sum::<f64>().sqrt();
            if r > 1e-6 {
                return [p[0] / r, p[1] / r, p[2] / r];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_the_reference_splitmix64() {
        // The first outputs of the reference implementation for state 0 (tag mixing aside).
        let mut r = SplitMix64 { state: 0 };
        assert_eq!(r.next_u64(), 0xe220_a839_7b1d_cdaf);
        assert_eq!(r.next_u64(), 0x6e78_9e6a_a1b9_65f4);
        assert_eq!(r.next_u64(), 0x06c4_5d18_8009_454f);
    }

    #[test]
    fn draws_have_the_right_distributions() {
        let mut r = SplitMix64::new(7, "test");
        let n = 200_000;
        let (mut mean, mut r2, mut up) = (0.0, 0.0, 0.0);
        for _ in 0..n {
            let u = r.uniform();
            assert!((0.0..1.0).contains(&u));
            mean += u / n as f64;
            let b = r.in_unit_ball();
            r2 += b.iter().map(|x| x * x).sum::<f64>().sqrt() / n as f64;
            let s = r.on_unit_sphere();
            assert!((s.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12);
            up += s[2] / n as f64;
        }
        assert!((mean - 0.5).abs() < 0.003, "{mean}");
        // The radius of a uniform point in the unit ball has mean 3/4.
        assert!((r2 - 0.75).abs() < 0.003, "{r2}");
        assert!(up.abs() < 0.005, "{up}");
        let counts = (0..30_000).fold([0usize; 3], |mut c, _| {
            c[r.below(3)] += 1;
            c
        });
        assert!(
            counts.iter().all(|&c| (9_500..10_500).contains(&c)),
            "{counts:?}"
        );
    }

    #[test]
    fn tags_separate_streams() {
        assert_ne!(
            SplitMix64::new(5, "start").next_u64(),
            SplitMix64::new(5, "direction").next_u64()
        );
    }
}
