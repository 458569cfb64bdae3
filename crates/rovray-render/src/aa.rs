//! Anti-aliasing as POV-Ray 3.7 samples it, block by block: method 1
//! (supersample pixels that differ from their left or upper neighbour on a
//! fixed grid) and method 2 (recursive subdivision of pixel corners), with
//! POV-Ray's hash-based jitter, so a render matches POV-Ray's sample positions.

use crate::jitter::jitter_2d;
use crate::output::Curve;
use crate::trace::TraceColour;
use rovray_scene::Rgb;

/// Anti-aliasing settings (`+A`, `+AM`, `+R`, `+J`, `+AG`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Antialias {
    /// 1 (non-recursive) or 2 (adaptive recursive).
    pub method: u32,
    /// Colour difference that triggers supersampling.
    pub threshold: f32,
    /// Depth (`+R`, 1..=9).
    pub depth: u32,
    /// Jitter amount (0: off).
    pub jitter: f64,
    /// Anti-aliasing gamma.
    pub gamma: f32,
}

/// One block's pixel rectangle.
#[derive(Clone, Copy)]
pub struct BlockRect {
    /// First column.
    pub left: i32,
    /// First row.
    pub top: i32,
    /// Width.
    pub width: i32,
    /// Height.
    pub height: i32,
}

/// Compares samples after the anti-aliasing gamma curve.
struct Comparator {
    working: Curve,
    gamma: f32,
    threshold: f32,
}

impl Comparator {
    fn encode(&self, c: TraceColour) -> [f32; 4] {
        let e = |v: f32| self.working.decode(v).max(0.0).powf(1.0 / self.gamma);
        [e(c.rgb.r), e(c.rgb.g), e(c.rgb.b), c.t]
    }

    /// Whether two encoded samples differ enough to supersample.
    fn differ(&self, a: &[f32; 4], b: &[f32; 4]) -> bool {
        let d: f32 = (0..4).map(|i| (a[i] - b[i]).abs()).sum();
        d >= self.threshold
    }
}

fn add(a: TraceColour, b: TraceColour) -> TraceColour {
    TraceColour {
        rgb: a.rgb + b.rgb,
        t: a.t + b.t,
    }
}

fn scale(a: TraceColour, k: f32) -> TraceColour {
    TraceColour {
        rgb: Rgb::new(a.rgb.r / k, a.rgb.g / k, a.rgb.b / k),
        t: a.t / k,
    }
}

/// Renders one block with anti-aliasing; `sample(x, y)` traces the camera
/// ray through sample position `(x, y)`. Returns the block's pixels row by row.
pub fn render_block(
    aa: &Antialias,
    working: Curve,
    r: BlockRect,
    sample: &mut dyn FnMut(f64, f64) -> TraceColour,
) -> Vec<TraceColour> {
    let cmp = Comparator {
        working,
        gamma: aa.gamma,
        threshold: aa.threshold,
    };
    match aa.method {
        2 => method2(aa, &cmp, r, sample),
        _ => method1(aa, &cmp, r, sample),
    }
}

/// POV-Ray's `SupersampleOnePixel`: a `depth × depth` grid plus the centre.
fn supersample(
    aa: &Antialias,
    x: f64,
    y: f64,
    mut col: TraceColour,
    sample: &mut dyn FnMut(f64, f64) -> TraceColour,
) -> TraceColour {
    let n = aa.depth as f64;
    let step = 1.0 / n;
    let range = 0.5 - step * 0.5;
    let js = aa.jitter / n;
    let mut yy = -range;
    while yy <= range + 1e-10 {
        let mut xx = -range;
        while xx <= range + 1e-10 {
            let c = if js > 0.0 {
                let (rx, ry) = jitter_2d(x + xx, y + yy);
                sample(x + xx + rx * js, y + yy + ry * js)
            } else {
                sample(x + xx, y + yy)
            };
            col = add(col, c);
            xx += step;
        }
        yy += step;
    }
    scale(col, (aa.depth * aa.depth + 1) as f32)
}

fn method1(
    aa: &Antialias,
    cmp: &Comparator,
    r: BlockRect,
    sample: &mut dyn FnMut(f64, f64) -> TraceColour,
) -> Vec<TraceColour> {
    // Pixels with a frame: row −1 above and column −1 left of the block.
    let fw = (r.width + 1) as usize;
    let idx = |x: i32, y: i32| ((y - r.top + 1) as usize) * fw + (x - r.left + 1) as usize;
    let mut px = vec![TraceColour::default(); fw * (r.height + 1) as usize];
    // Each pixel's colour encoded once for the comparisons with its
    // neighbours (again when supersampling changes it).
    let mut enc = vec![[0.0f32; 4]; px.len()];
    let mut done = vec![false; px.len()];
    for x in r.left..r.left + r.width {
        let i = idx(x, r.top - 1);
        px[i] = sample(x as f64, r.top as f64 - 1.0);
        enc[i] = cmp.encode(px[i]);
        done[i] = true;
    }
    for y in r.top..r.top + r.height {
        let i = idx(r.left - 1, y);
        px[i] = sample(r.left as f64 - 1.0, y as f64);
        enc[i] = cmp.encode(px[i]);
        done[i] = true;
        for x in r.left..r.left + r.width {
            let (c, l, t) = (idx(x, y), idx(x - 1, y), idx(x, y - 1));
            px[c] = sample(x as f64, y as f64);
            enc[c] = cmp.encode(px[c]);
            let left_diff = cmp.differ(&enc[l], &enc[c]);
            let top_diff = cmp.differ(&enc[t], &enc[c]);
            if left_diff && !done[l] {
                px[l] = supersample(aa, x as f64 - 1.0, y as f64, px[l], sample);
                enc[l] = cmp.encode(px[l]);
                done[l] = true;
            }
            if top_diff && !done[t] {
                px[t] = supersample(aa, x as f64, y as f64 - 1.0, px[t], sample);
                enc[t] = cmp.encode(px[t]);
                done[t] = true;
            }
            if left_diff || top_diff {
                px[c] = supersample(aa, x as f64, y as f64, px[c], sample);
                enc[c] = cmp.encode(px[c]);
                done[c] = true;
            }
        }
    }
    let mut out = Vec::with_capacity((r.width * r.height) as usize);
    for y in r.top..r.top + r.height {
        for x in r.left..r.left + r.width {
            out.push(px[idx(x, y)]);
        }
    }
    out
}

/// The sub-pixel sample grid of one pixel for method 2.
struct Subdivision {
    size: usize,
    colours: Vec<TraceColour>,
    /// The colours encoded for comparison.
    encoded: Vec<[f32; 4]>,
    sampled: Vec<bool>,
}

impl Subdivision {
    fn set(&mut self, x: usize, y: usize, c: TraceColour, e: [f32; 4]) {
        self.colours[x + y * self.size] = c;
        self.encoded[x + y * self.size] = e;
        self.sampled[x + y * self.size] = true;
    }

    fn get(&self, x: usize, y: usize) -> (TraceColour, &[f32; 4]) {
        (self.colours[x + y * self.size], &self.encoded[x + y * self.size])
    }

    fn sampled(&self, x: usize, y: usize) -> bool {
        self.sampled[x + y * self.size]
    }
}

fn method2(
    aa: &Antialias,
    cmp: &Comparator,
    r: BlockRect,
    sample: &mut dyn FnMut(f64, f64) -> TraceColour,
) -> Vec<TraceColour> {
    let cw = (r.width + 1) as usize;
    let ci = |x: i32, y: i32| ((y - r.top) as usize) * cw + (x - r.left) as usize;
    let mut corners = vec![(TraceColour::default(), [0.0f32; 4]); cw * (r.height + 1) as usize];
    for y in r.top..=r.top + r.height {
        for x in r.left..=r.left + r.width {
            let c = sample(x as f64 - 0.5, y as f64 - 0.5);
            corners[ci(x, y)] = (c, cmp.encode(c));
        }
    }
    let sub = 1usize << aa.depth;
    let js = aa.jitter / ((1u32 << aa.depth) + 1) as f64;
    let mut buf = Subdivision {
        size: sub + 1,
        colours: vec![TraceColour::default(); (sub + 1) * (sub + 1)],
        encoded: vec![[0.0; 4]; (sub + 1) * (sub + 1)],
        sampled: vec![false; (sub + 1) * (sub + 1)],
    };
    let mut out = Vec::with_capacity((r.width * r.height) as usize);
    for y in r.top..r.top + r.height {
        for x in r.left..r.left + r.width {
            buf.sampled.iter_mut().for_each(|s| *s = false);
            for (bx, by, cx, cy) in [
                (0, 0, x, y),
                (0, sub, x, y + 1),
                (sub, 0, x + 1, y),
                (sub, sub, x + 1, y + 1),
            ] {
                let (c, e) = corners[ci(cx, cy)];
                buf.set(bx, by, c, e);
            }
            let level = aa.depth as i32 - 1;
            out.push(subdivide(
                cmp,
                js,
                x as f64,
                y as f64,
                0.5,
                (0, 0),
                sub,
                &mut buf,
                level,
                sample,
            ));
        }
    }
    out
}

#[allow(clippy::too_many_arguments)]
fn subdivide(
    cmp: &Comparator,
    js: f64,
    x: f64,
    y: f64,
    d: f64,
    (bx, by): (usize, usize),
    step: usize,
    buf: &mut Subdivision,
    level: i32,
    sample: &mut dyn FnMut(f64, f64) -> TraceColour,
) -> TraceColour {
    let (c00, e00) = buf.get(bx, by);
    let (c02, e02) = buf.get(bx, by + step);
    let (c20, e20) = buf.get(bx + step, by);
    let (c22, e22) = buf.get(bx + step, by + step);
    let split = level > 0
        && (cmp.differ(e00, e02)
            || cmp.differ(e00, e20)
            || cmp.differ(e00, e22)
            || cmp.differ(e02, e20)
            || cmp.differ(e02, e22)
            || cmp.differ(e20, e22));
    if !split {
        return scale(add(add(add(c00, c02), c20), c22), 4.0);
    }
    let half = step / 2;
    let mut at = |bx: usize, by: usize, sx: f64, sy: f64, buf: &mut Subdivision| {
        if !buf.sampled(bx, by) {
            let c = if js > 0.0 {
                let (rx, ry) = jitter_2d(sx, sy);
                sample(sx + rx * js, sy + ry * js)
            } else {
                sample(sx, sy)
            };
            buf.set(bx, by, c, cmp.encode(c));
        }
    };
    at(bx, by + half, x - d, y, buf);
    at(bx + half, by, x, y - d, buf);
    at(bx + step, by + half, x + d, y, buf);
    at(bx + half, by + step, x, y + d, buf);
    at(bx + half, by + half, x, y, buf);
    let d2 = d * 0.5;
    let q00 = subdivide(cmp, js, x - d2, y - d2, d2, (bx, by), half, buf, level - 1, sample);
    let q01 = subdivide(
        cmp,
        js,
        x - d2,
        y + d2,
        d2,
        (bx, by + half),
        half,
        buf,
        level - 1,
        sample,
    );
    let q10 = subdivide(
        cmp,
        js,
        x + d2,
        y - d2,
        d2,
        (bx + half, by),
        half,
        buf,
        level - 1,
        sample,
    );
    let q11 = subdivide(
        cmp,
        js,
        x + d2,
        y + d2,
        d2,
        (bx + half, by + half),
        half,
        buf,
        level - 1,
        sample,
    );
    scale(add(add(add(q00, q01), q10), q11), 4.0)
}
