//! Bounding cylinders of lathes and surfaces of revolution: for each
//! segment a hollow cylinder between two radii and two heights; a ray
//! yields the segments it may cross, sorted by entry depth (POV-Ray's
//! `bcyl` scheme, including its classification of the crossings).

use glam::DVec3;

/// The rings and heights of all segments, each stored once.
#[derive(Clone, Debug)]
pub struct BCyl {
    /// Distinct squared radii.
    radii2: Vec<f64>,
    /// Distinct heights.
    heights: Vec<f64>,
    /// Per segment: indices of r1, r2, h1, h2.
    entries: Vec<[usize; 4]>,
}

fn index_of(list: &mut Vec<f64>, v: f64) -> usize {
    match list.iter().position(|&x| x == v) {
        Some(i) => i,
        None => {
            list.push(v);
            list.len() - 1
        }
    }
}

impl BCyl {
    /// Bounding cylinders for segments with radius ranges `[r1, r2]` and
    /// height ranges `[h1, h2]`.
    pub fn new(ranges: &[(f64, f64, f64, f64)]) -> BCyl {
        let mut radii = Vec::new();
        let mut heights = Vec::new();
        let mut idx = Vec::with_capacity(ranges.len());
        for &(r1, r2, h1, h2) in ranges {
            let a = index_of(&mut radii, r1);
            let b = index_of(&mut radii, r2);
            let c = index_of(&mut heights, h1);
            let d = index_of(&mut heights, h2);
            idx.push([a, b, c, d]);
        }
        BCyl {
            radii2: radii.iter().map(|r| r * r).collect(),
            heights,
            entries: idx,
        }
    }

    /// The height of height index `i`.
    pub fn height(&self, i: usize) -> f64 {
        self.heights[i]
    }

    /// The height indices of segment `s`.
    pub fn segment_heights(&self, s: usize) -> (usize, usize) {
        (self.entries[s][2], self.entries[s][3])
    }

    /// Segments the local ray `(p, d)` may cross, as (entry depth, segment),
    /// in increasing entry depth, handed to `f` (the list is reused between
    /// rays).
    pub fn with_crossings<R>(&self, p: DVec3, d: DVec3, f: impl FnOnce(&[(f64, usize)]) -> R) -> R {
        SCRATCH.with_borrow_mut(|scratch| {
            self.crossings(p, d, scratch);
            f(&scratch.out)
        })
    }

    /// Fills `scratch.out` with what [`BCyl::with_crossings`] hands on.
    fn crossings(&self, p: DVec3, d: DVec3, scratch: &mut Scratch) {
        let Scratch { planes, cylinders, out } = scratch;
        let a = d.x * d.x + d.z * d.z;
        let b = p.x * d.x + p.z * d.z;
        let c = p.x * p.x + p.z * p.z;
        // Ring radius² where the ray crosses each height plane.
        planes.clear();
        planes.extend(self.heights.iter().map(|&h| {
            (d.y.abs() > 1e-10).then(|| {
                let k = (h - p.y) / d.y;
                (k, k * (a * k + 2.0 * b) + c)
            })
        }));
        // Depth and height of the two crossings of each cylinder.
        cylinders.clear();
        cylinders.extend(self.radii2.iter().map(|&r2| {
            if r2 <= 1e-10 {
                return None;
            }
            let disc = b * b - a * (c - r2);
            if disc <= 0.0 {
                return None;
            }
            let s = disc.sqrt();
            let k1 = (-b + s) / a;
            let k2 = (-b - s) / a;
            Some([(k1, p.y + k1 * d.y), (k2, p.y + k2 * d.y)])
        }));
        out.clear();
        for (seg, e) in self.entries.iter().enumerate() {
            let (r1, r2) = (self.radii2[e[0]], self.radii2[e[1]]);
            let (h1, h2) = (self.heights[e[2]], self.heights[e[3]]);
            // At most two planes and two crossings of each cylinder.
            let mut buf = [0.0f64; 6];
            let mut n = 0;
            for hi in [e[3], e[2]] {
                if let Some((k, rr)) = planes[hi] {
                    if rr >= r1 && rr <= r2 {
                        buf[n] = k;
                        n += 1;
                    }
                }
            }
            for ri in [e[0], e[1]] {
                if let Some(hits) = cylinders[ri] {
                    for (k, h) in hits {
                        if h >= h1 && h <= h2 {
                            buf[n] = k;
                            n += 1;
                        }
                    }
                }
            }
            let dist = &mut buf[..n];
            // Bubble sort, as POV-Ray does (stable for equal values).
            for i in 0..dist.len() {
                for j in 0..dist.len().saturating_sub(i + 1) {
                    if dist[j] > dist[j + 1] {
                        dist.swap(j, j + 1);
                    }
                }
            }
            let entry = match dist.len() {
                0 => continue,
                2 => {
                    if dist[0] > 1e-10 {
                        dist[0]
                    } else if dist[1] > 1e-10 {
                        0.0
                    } else {
                        continue;
                    }
                }
                4 => {
                    if dist[0] > 1e-10 {
                        dist[0]
                    } else if dist[1] > 1e-10 {
                        0.0
                    } else if dist[2] > 1e-10 {
                        dist[2]
                    } else if dist[3] > 1e-10 {
                        0.0
                    } else {
                        continue;
                    }
                }
                _ => dist[0],
            };
            let at = out.iter().position(|&(d, _)| d >= entry).unwrap_or(out.len());
            out.insert(at, (entry, seg));
        }
    }
}

/// The lists a crossing search fills, kept per thread between rays.
#[derive(Default)]
struct Scratch {
    /// Per height: where the ray crosses its plane and the radius² there.
    planes: Vec<Option<(f64, f64)>>,
    /// Per radius: depth and height of the ray's two cylinder crossings.
    cylinders: Vec<Option<[(f64, f64); 2]>>,
    /// The segments the ray may cross, by entry depth.
    out: Vec<(f64, usize)>,
}

thread_local! {
    static SCRATCH: std::cell::RefCell<Scratch> = std::cell::RefCell::new(Scratch::default());
}
