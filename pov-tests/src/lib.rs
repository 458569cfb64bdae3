//! Image comparison against POV-Ray: the verdicts (exact, close), the
//! side-by-side picture written when images differ, and in-process rendering
//! of a scene file the way the `rovray` command renders it.

use image::{Rgb, RgbImage};
use rovray_cli::options::Options;
use rovray_cli::settings::{parse_options, render_options};
use rovray_render::Encoding;
use std::path::Path;

/// How close two images are.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Verdict {
    /// At least 99.9 % of pixels within 1/255 on every channel.
    Exact,
    /// At least 99 % of pixels within 8/255.
    Close,
    /// Neither.
    Different,
}

impl Verdict {
    /// Lower-case name.
    pub fn name(self) -> &'static str {
        match self {
            Verdict::Exact => "exact",
            Verdict::Close => "close",
            Verdict::Different => "different",
        }
    }
}

/// The result of comparing two images.
#[derive(Clone, Copy, Debug)]
pub struct Comparison {
    /// Fraction of pixels within 1/255 on every channel.
    pub within_1: f64,
    /// Fraction of pixels within 8/255 on every channel.
    pub within_8: f64,
    /// Largest channel difference.
    pub max_diff: u8,
    /// The verdict.
    pub verdict: Verdict,
}

/// Per-channel mean and standard deviation (in 1/255 steps) of each of
/// the 4×4 tiles of an image, for scenes whose pixels are random (`crand`):
/// what must agree there is the noise's level and strength, not its pixels.
pub fn tile_statistics(img: &RgbImage) -> Vec<[(f64, f64); 3]> {
    let (w, h) = img.dimensions();
    let mut out = Vec::new();
    for ty in 0..4 {
        for tx in 0..4 {
            let mut sum = [0.0f64; 3];
            let mut sq = [0.0f64; 3];
            let mut n = 0.0;
            for y in ty * h / 4..(ty + 1) * h / 4 {
                for x in tx * w / 4..(tx + 1) * w / 4 {
                    let p = img.get_pixel(x, y);
                    for c in 0..3 {
                        let v = p[c] as f64;
                        sum[c] += v;
                        sq[c] += v * v;
                    }
                    n += 1.0;
                }
            }
            out.push(std::array::from_fn(|c| {
                let mean = sum[c] / n;
                (mean, (sq[c] / n - mean * mean).max(0.0).sqrt())
            }));
        }
    }
    out
}

/// Whether two images of a random scene agree in every tile's mean (within
/// 2/255) and noise strength (standard deviations within 15 % and 1.5/255);
/// None when they do, else what differs.
pub fn statistics_differ(ours: &RgbImage, reference: &RgbImage) -> Option<String> {
    if ours.dimensions() != reference.dimensions() {
        return Some("sizes differ".into());
    }
    let (a, b) = (tile_statistics(ours), tile_statistics(reference));
    for (k, (ta, tb)) in a.iter().zip(&b).enumerate() {
        for c in 0..3 {
            let ((ma, sa), (mb, sb)) = (ta[c], tb[c]);
            if (ma - mb).abs() > 2.0 || (sa - sb).abs() > 0.15 * sb.max(sa) + 1.5 {
                return Some(format!(
                    "tile {k} channel {c}: mean {ma:.2} vs {mb:.2}, deviation {sa:.2} vs {sb:.2}"
                ));
            }
        }
    }
    None
}

/// Compares `ours` with `reference` pixel by pixel.
pub fn compare(ours: &RgbImage, reference: &RgbImage) -> Comparison {
    if ours.dimensions() != reference.dimensions() {
        return Comparison {
            within_1: 0.0,
            within_8: 0.0,
            max_diff: 255,
            verdict: Verdict::Different,
        };
    }
    let (mut n1, mut n8, mut max) = (0usize, 0usize, 0u8);
    for (a, b) in ours.pixels().zip(reference.pixels()) {
        let d = (0..3).map(|i| a[i].abs_diff(b[i])).max().unwrap_or(0);
        max = max.max(d);
        n1 += usize::from(d <= 1);
        n8 += usize::from(d <= 8);
    }
    let total = (ours.width() * ours.height()).max(1) as f64;
    let (within_1, within_8) = (n1 as f64 / total, n8 as f64 / total);
    let verdict = if within_1 >= 0.999 {
        Verdict::Exact
    } else if within_8 >= 0.99 {
        Verdict::Close
    } else {
        Verdict::Different
    };
    Comparison {
        within_1,
        within_8,
        max_diff: max,
        verdict,
    }
}

/// rovray's image, the reference and their difference amplified ×16, side
/// by side in one picture.
pub fn side_by_side(ours: &RgbImage, reference: &RgbImage) -> RgbImage {
    let (w, h) = reference.dimensions();
    let mut out = RgbImage::new(w * 3, h);
    for y in 0..h {
        for x in 0..w {
            let b = *reference.get_pixel(x, y);
            let a = if x < ours.width() && y < ours.height() {
                *ours.get_pixel(x, y)
            } else {
                Rgb([255, 0, 255])
            };
            out.put_pixel(x, y, a);
            out.put_pixel(x + w, y, b);
            let d = Rgb([0, 1, 2].map(|i| (a[i].abs_diff(b[i]) as u32 * 16).min(255) as u8));
            out.put_pixel(x + 2 * w, y, d);
        }
    }
    out
}

/// The extra POV-Ray options a scene asks for on a `// render: …` line
/// among its first lines (the reference images are rendered with them too).
pub fn scene_options(text: &str) -> Vec<String> {
    text.lines()
        .take(5)
        .filter_map(|l| l.strip_prefix("// render:"))
        .flat_map(|l| l.split_whitespace().map(str::to_string))
        .collect()
}

/// Renders a scene file in-process to 8-bit RGB at `width × height` with
/// POV-Ray options `args`, through the same settings code as `rovray`.
pub fn render_file(scene: &Path, width: u32, height: u32, args: &[String]) -> Result<RgbImage, String> {
    let mut all = vec![format!("+W{width}"), format!("+H{height}"), "-A".to_string()];
    all.extend(args.iter().cloned());
    let o = Options::from_args(&all, false)?;
    let out = rovray_sdl::parse_file(scene, parse_options(&o, scene));
    let parsed = match &out.result {
        Err(d) => return Err(d.render(&out.sources)),
        Ok(_) if !out.unsupported.is_empty() => {
            return Err(out.unsupported.iter().map(|d| d.render(&out.sources)).collect())
        }
        Ok(s) => s,
    };
    let rendered = rovray_render::render(parsed, &render_options(&o), &|_, _| {});
    let enc = Encoding::for_scene(parsed.settings.assumed_gamma, parsed.version, o.file_gamma);
    let bytes = rovray_render::output::encode_rgb8(&rendered.image, &enc);
    RgbImage::from_raw(width, height, bytes).ok_or_else(|| "image size mismatch".to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn verdicts_follow_the_thresholds() {
        let a = RgbImage::from_pixel(100, 10, Rgb([10, 10, 10]));
        let mut b = a.clone();
        assert_eq!(compare(&a, &b).verdict, Verdict::Exact);
        b.put_pixel(0, 0, Rgb([12, 10, 10]));
        assert_eq!(compare(&a, &b).verdict, Verdict::Exact, "one pixel in 1000 may differ");
        b.put_pixel(1, 0, Rgb([12, 10, 10]));
        assert_eq!(compare(&a, &b).verdict, Verdict::Close);
        for x in 0..11 {
            b.put_pixel(x, 1, Rgb([30, 10, 10]));
        }
        assert_eq!(compare(&a, &b).verdict, Verdict::Different);
    }
}
