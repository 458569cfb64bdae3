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
    /// in increasing entry depth.
    pub fn intersect(&self, p: DVec3, d: DVec3) -> Vec<(f64, usize)> {
        let a = d.x * d.x + d.z * d.z;
        let b = p.x * d.x + p.z * d.z;
        let c = p.x * p.x + p.z * p.z;
        // Ring radius² where the ray crosses each height plane.
        let planes: Vec<Option<(f64, f64)>> = self
            .heights
            .iter()
            .map(|&h| {
                (d.y.abs() > 1e-10).then(|| {
                    let k = (h - p.y) / d.y;
                    (k, k * (a * k + 2.0 * b) + c)
                })
            })
            .collect();
        // Depth and height of the two crossings of each cylinder.
        let cylinders: Vec<Option<[(f64, f64); 2]>> = self
            .radii2
            .iter()
            .map(|&r2| {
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
            })
            .collect();
        let mut out: Vec<(f64, usize)> = Vec::new();
        for (seg, e) in self.entries.iter().enumerate() {
            let (r1, r2) = (self.radii2[e[0]], self.radii2[e[1]]);
            let (h1, h2) = (self.heights[e[2]], self.heights[e[3]]);
            let mut dist: Vec<f64> = Vec::with_capacity(6);
            for hi in [e[3], e[2]] {
                if let Some((k, rr)) = planes[hi] {
                    if rr >= r1 && rr <= r2 {
                        dist.push(k);
                    }
                }
            }
            for ri in [e[0], e[1]] {
                if let Some(hits) = cylinders[ri] {
                    for (k, h) in hits {
                        if h >= h1 && h <= h2 {
                            dist.push(k);
                        }
                    }
                }
            }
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
        out
    }
}
