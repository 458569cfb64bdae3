//! Focal blur as POV-Ray 3.7 traces it: every pixel sample shoots batches
//! of rays from points of the lens disc (a hexagonal grid, then a Halton
//! sequence), each at a jittered sub-pixel position, and stops once the
//! colour variance passes a chi-square confidence test.

use crate::chi2::chi_square_inverse;
use crate::jitter::jitter_2d;
use crate::noise::hash_table;
use crate::ray::Ray;
use crate::trace::TraceColour;
use glam::{DVec2, DVec3};
use rovray_scene::{Camera, FocalBlur, Rgb};

/// The 4-point grid of small sample counts.
const GRID1: [[f64; 2]; 4] = [[-0.25, 0.25], [0.25, 0.25], [-0.25, -0.25], [0.25, -0.25]];

/// The 7-point hexagonal grid.
const HEX2: [[f64; 2]; 7] = [
    [-0.288675, 0.0],
    [0.0, 0.0],
    [0.288675, 0.0],
    [-0.144338, 0.25],
    [-0.144338, -0.25],
    [0.144338, 0.25],
    [0.144338, -0.25],
];

/// The 19-point hexagonal grid.
const HEX3: [[f64; 2]; 19] = [
    [-0.19245, 0.333333],
    [-0.19245, -0.333333],
    [0.19245, 0.333333],
    [0.19245, -0.333333],
    [0.3849, 0.0],
    [-0.3849, 0.0],
    [0.0, 0.0],
    [0.0, 0.333333],
    [0.0, -0.333333],
    [-0.288675, 0.166667],
    [-0.288675, -0.166667],
    [0.288675, 0.166667],
    [0.288675, -0.166667],
    [-0.096225, 0.166667],
    [-0.096225, -0.166667],
    [0.096225, 0.166667],
    [0.096225, -0.166667],
    [-0.19245, 0.0],
    [0.19245, 0.0],
];

/// The 37-point hexagonal grid.
const HEX4: [[f64; 2]; 37] = [
    [0.0, 0.0],
    [-0.216506, 0.375],
    [0.216506, -0.375],
    [-0.216506, -0.375],
    [0.216506, 0.375],
    [-0.433013, 0.0],
    [0.433013, 0.0],
    [-0.144338, 0.25],
    [0.144338, -0.25],
    [-0.144338, -0.25],
    [0.144338, 0.25],
    [-0.288675, 0.0],
    [0.288675, 0.0],
    [-0.072169, 0.125],
    [0.072169, -0.125],
    [-0.072169, -0.125],
    [0.072169, 0.125],
    [-0.144338, 0.0],
    [0.144338, 0.0],
    [-0.360844, 0.125],
    [-0.360844, -0.125],
    [0.360844, 0.125],
    [0.360844, -0.125],
    [-0.288675, 0.25],
    [-0.288675, -0.25],
    [0.288675, 0.25],
    [0.288675, -0.25],
    [-0.072169, 0.375],
    [-0.072169, -0.375],
    [0.072169, 0.375],
    [0.072169, -0.375],
    [-0.216506, 0.125],
    [-0.216506, -0.125],
    [0.216506, 0.125],
    [0.216506, -0.125],
    [0.0, 0.25],
    [0.0, -0.25],
];

/// Rays per batch before each variance test, per grid.
const HEX2_BATCHES: &[usize] = &[7];
const HEX3_BATCHES: &[usize] = &[7, 6, 6];
const HEX4_BATCHES: &[usize] = &[7, 6, 6, 4, 4, 4, 4, 2];

/// Sub-pixel positions are chosen on a grid this fine.
const SUB_PIXEL_GRID: i32 = 16;

/// A camera's focal blur, prepared for a render.
pub struct Blur {
    aperture: f64,
    min_samples: usize,
    max_samples: usize,
    /// Lens points in the unit-diameter disc.
    grid: Vec<DVec2>,
    batches: &'static [usize],
    max_jitter: f64,
    /// Variance thresholds after n samples (index n − 1).
    thresholds: Vec<f64>,
    x_perp: DVec3,
    y_perp: DVec3,
    focal_distance: f64,
}

/// The radical inverse of `k` in `base`.
fn halton(mut k: u64, base: u64) -> f64 {
    let (mut h, mut q) = (0.0, 1.0 / base as f64);
    while k > 0 {
        h += (k % base) as f64 * q;
        k /= base;
        q /= base as f64;
    }
    h
}

impl Blur {
    /// The blur of `camera`, or None without one.
    pub fn new(camera: &Camera) -> Option<Blur> {
        let fb: &FocalBlur = camera.focal_blur.as_ref()?;
        let n = fb.max_samples;
        let (standard, batches, max_jitter): (&[[f64; 2]], &'static [usize], f64) = if n >= 37 {
            (
                &HEX4,
                HEX4_BATCHES,
                if n == 37 { 0.0721688 } else { 0.5 / (n as f64).sqrt() },
            )
        } else if n >= 19 {
            (
                &HEX3,
                HEX3_BATCHES,
                if n == 19 { 0.096225 } else { 0.5 / (n as f64).sqrt() },
            )
        } else if n >= 7 {
            (
                &HEX2,
                HEX2_BATCHES,
                if n == 7 { 0.144338 } else { 0.5 / (n as f64).sqrt() },
            )
        } else {
            (&GRID1, &[], 0.5 / (n as f64).sqrt())
        };
        let mut grid: Vec<DVec2> = standard.iter().take(n).map(|p| DVec2::new(p[0], p[1])).collect();
        if n > standard.len() {
            extend_grid(&mut grid, n);
        }
        let thresholds = if n > 1 {
            let t1 = fb.variance / chi_square_inverse((n - 1) as f64, fb.confidence);
            (0..n)
                .map(|i| t1 * chi_square_inverse((i + 1) as f64, fb.confidence))
                .collect()
        } else {
            vec![0.0]
        };
        let d = camera.direction;
        let x_perp = camera.up.cross(d).normalize();
        let y_perp = d.cross(x_perp).normalize();
        Some(Blur {
            aperture: fb.aperture,
            min_samples: fb.min_samples,
            max_samples: n,
            grid,
            batches,
            max_jitter,
            thresholds,
            x_perp,
            y_perp,
            focal_distance: fb.focal_distance / d.length(),
        })
    }

    /// The lens ray of sample `number` for the projection's ray `(origin
    /// ignored, unnormalised direction)` at shifted position (xs, ys).
    pub fn lens_ray(&self, camera: &Camera, dir: DVec3, xs: f64, ys: f64, number: usize) -> (DVec3, DVec3) {
        let r = self.aperture * 0.5;
        let (jx, jy) = jitter_2d(xs, ys);
        let (jx, jy) = (jx * self.max_jitter * 2.0, jy * self.max_jitter * 2.0);
        let s = self.grid[number];
        let deflection = self.x_perp * (r * (s.x + jx)) - self.y_perp * (r * (s.y + jy));
        let d = dir * self.focal_distance - deflection;
        (camera.location + deflection, d.normalize())
    }

    /// One pixel sample at (x, y): rays through the lens until the variance
    /// test passes; `ray_at(x, y, n)` makes sample n's ray (None where the
    /// projection sends none) and `trace` traces it.
    pub fn sample(
        &self,
        x: f64,
        y: f64,
        mut ray_at: impl FnMut(f64, f64, usize) -> Option<Ray>,
        mut trace: impl FnMut(&Ray) -> TraceColour,
    ) -> TraceColour {
        let h = hash_table();
        let seed = (x * 313.0 + 11.0) as i32 + (y * 311.0 + 17.0) as i32;
        let random = |v: i32| h[(v & 0x0fff) as usize] as i32;
        let mut sum = [0.0f32; 4];
        let mut s1 = [0.0f32; 4];
        let mut s2 = [0.0f32; 4];
        let mut n = 0usize;
        let mut level = 0;
        loop {
            let batch = match self.batches.get(level) {
                Some(&b) => {
                    level += 1;
                    b
                }
                None => 4,
            };
            let mut i = 0;
            while i < batch && n < self.max_samples {
                let dxi = random(seed + n as i32) % SUB_PIXEL_GRID;
                let dyi = random(seed + n as i32 + 1) % SUB_PIXEL_GRID;
                let grid = (2 * SUB_PIXEL_GRID) as f64;
                let mut dx = (2 * dxi + 1) as f64 / grid - 0.5;
                let mut dy = (2 * dyi + 1) as f64 / grid - 0.5;
                let (rx, ry) = jitter_2d(dx, dy);
                dx += (rx - 0.5) / SUB_PIXEL_GRID as f64;
                dy += (ry - 0.5) / SUB_PIXEL_GRID as f64;
                let c = match ray_at(x + dx, y + dy, n) {
                    Some(ray) => {
                        let c = trace(&ray);
                        let v = [c.rgb.r, c.rgb.g, c.rgb.b, c.t];
                        for k in 0..4 {
                            sum[k] += v[k];
                        }
                        v
                    }
                    None => [0.0, 0.0, 0.0, 1.0],
                };
                for k in 0..4 {
                    s1[k] += c[k];
                    s2[k] += c[k] * c[k];
                }
                n += 1;
                i += 1;
            }
            let nd = n as f64;
            let threshold = self.thresholds[n - 1];
            // Each channel operation is done in double and stored in float.
            let settled = (0..4).all(|k| {
                let m = (s1[k] as f64 / nd) as f32;
                let mean_sq = (s2[k] as f64 / nd) as f32;
                let v = ((mean_sq - m * m) as f64 / nd) as f32;
                (v as f64).abs() < threshold
            });
            if (n >= self.min_samples && settled) || n >= self.max_samples {
                break;
            }
        }
        let nf = n as f32;
        TraceColour {
            rgb: Rgb::new(sum[0] / nf, sum[1] / nf, sum[2] / nf),
            t: sum[3] / nf,
        }
    }
}

/// Adds Halton disc points to the standard grid up to `n`, preferring
/// cells of a coarse grid that hold no point yet.
fn extend_grid(grid: &mut Vec<DVec2>, n: usize) {
    let g = 2 * (n as f64 / std::f64::consts::PI).sqrt().ceil() as usize + 1;
    let mut taken = vec![false; g * g];
    let cell = |p: DVec2| {
        let cx = (((p.x + 0.5) * g as f64) as usize).min(g - 1);
        let cy = (((p.y + 0.5) * g as f64) as usize).min(g - 1);
        cy * g + cx
    };
    for p in grid.iter() {
        taken[cell(*p)] = true;
    }
    let period = 10 * n as u64;
    let mut k = 0u64;
    let mut next = || {
        let idx = k % period + 1;
        k += 1;
        let r = (0.25 * halton(idx, 2)).sqrt();
        let t = 2.0 * std::f64::consts::PI * halton(idx, 3);
        DVec2::new(r * t.cos(), r * t.sin())
    };
    let mut remain = 10 * n;
    for i in grid.len()..n {
        let mut p = next();
        remain -= 1;
        while (taken[cell(p)] || p.length_squared() > 0.25) && remain > n - i {
            p = next();
            remain -= 1;
        }
        taken[cell(p)] = true;
        grid.push(p);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn halton_radical_inverse() {
        assert_eq!(halton(1, 2), 0.5);
        assert_eq!(halton(3, 2), 0.75);
        assert!((halton(5, 3) - (2.0 / 3.0 + 1.0 / 9.0)).abs() < 1e-12);
    }
}
