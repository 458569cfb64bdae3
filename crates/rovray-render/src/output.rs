//! Turning the float image into file samples: POV-Ray's gamma pipeline
//! (working gamma, file transfer curve, clipping, rounding), alpha handling,
//! and the PNG, PPM and OpenEXR writers.

use crate::Image;
use rovray_scene::{Behaviour, LanguageVersion, GREY_WEIGHTS};
use std::path::Path;

/// A transfer curve.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Curve {
    /// Values written as they are.
    Neutral,
    /// The sRGB curve.
    Srgb,
    /// A power law with this gamma.
    Power(f32),
}

impl Curve {
    /// A power law, neutral when within 1 % of 1.0 (as POV-Ray treats it).
    pub fn power(g: f32) -> Curve {
        if (g - 1.0).abs() < 0.01 {
            Curve::Neutral
        } else {
            Curve::Power(g)
        }
    }

    /// Linear → encoded.
    pub fn encode(self, v: f32) -> f32 {
        match self {
            Curve::Neutral => v,
            Curve::Srgb => {
                if v <= 0.0031308 {
                    12.92 * v
                } else {
                    1.055 * v.powf(1.0 / 2.4) - 0.055
                }
            }
            Curve::Power(g) => v.max(0.0).powf(1.0 / g),
        }
    }

    /// Encoded → linear.
    pub fn decode(self, v: f32) -> f32 {
        match self {
            Curve::Neutral => v,
            Curve::Srgb => {
                if v <= 0.04045 {
                    v / 12.92
                } else {
                    ((v + 0.055) / 1.055).powf(2.4)
                }
            }
            Curve::Power(g) => v.max(0.0).powf(g),
        }
    }
}

/// How rendered values become file values.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Encoding {
    /// Working colour space of the scene (`assumed_gamma`).
    pub working: Curve,
    /// File transfer curve (`File_Gamma`); None in legacy mode (no curve at all).
    pub file: Option<Curve>,
}

impl Encoding {
    /// The encoding POV-Ray 3.7 uses for a scene.
    pub fn for_scene(assumed_gamma: Option<f32>, version: LanguageVersion, file_gamma: Curve) -> Self {
        match assumed_gamma {
            Some(g) => Encoding {
                working: Curve::power(g),
                file: Some(file_gamma),
            },
            None if version.has(Behaviour::ImpliedAssumedGamma) => Encoding {
                working: Curve::Neutral,
                file: Some(file_gamma),
            },
            None => Encoding {
                working: Curve::Neutral,
                file: None,
            },
        }
    }

    /// A linear channel value to a file value in 0..=1 (before quantising).
    pub fn encode(&self, v: f32) -> f32 {
        let e = match self.file {
            None => v,
            Some(f) => f.encode(self.working.decode(v)),
        };
        e.clamp(0.0, 1.0)
    }

    /// The value undone to linear light (for EXR).
    pub fn linear(&self, v: f32) -> f32 {
        match self.file {
            None => v,
            Some(_) => self.working.decode(v),
        }
    }
}

/// Output file formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// PNG.
    Png,
    /// Portable pixmap.
    Ppm,
    /// OpenEXR (half float, linear).
    Exr,
}

fn quantise(e: f32, bits: u32) -> u32 {
    let maxv = ((1u32 << bits) - 1) as f32;
    (e * maxv + 0.5).floor() as u32
}

/// Encoded samples, row by row (RGB or RGBA), encoded on every thread.
fn samples(img: &Image, enc: &Encoding, alpha: bool, bits: u32) -> Vec<u32> {
    use rayon::prelude::*;
    const CHUNK: usize = 4096;
    let per = if alpha { 4 } else { 3 };
    let mut out = vec![0; img.pixels.len() * per];
    out.par_chunks_mut(CHUNK * per)
        .zip(img.pixels.par_chunks(CHUNK))
        .for_each(|(out, pixels)| {
            for (o, px) in out.chunks_exact_mut(per).zip(pixels) {
                let mut rgb = [px.rgb.r, px.rgb.g, px.rgb.b];
                if alpha {
                    let mut a = 1.0 - px.t;
                    let y = GREY_WEIGHTS[0] * rgb[0] + GREY_WEIGHTS[1] * rgb[1] + GREY_WEIGHTS[2] * rgb[2];
                    if y > a {
                        a = y.min(1.0);
                    }
                    let div = if a == 0.0 { 1e-6 } else { a };
                    for c in &mut rgb {
                        *c /= div;
                    }
                    o[3] = quantise(a.clamp(0.0, 1.0), bits);
                }
                for (o, c) in o.iter_mut().zip(rgb) {
                    *o = quantise(enc.encode(c), bits);
                }
            }
        });
    out
}

/// The image as 8-bit RGB samples, as an 8-bit PNG without alpha stores them.
pub fn encode_rgb8(img: &Image, enc: &Encoding) -> Vec<u8> {
    samples(img, enc, false, 8).into_iter().map(|v| v as u8).collect()
}

/// Writes `img` to `path` in `format`.
pub fn write(img: &Image, path: &Path, format: Format, enc: &Encoding, alpha: bool, bits: u32) -> Result<(), String> {
    match format {
        Format::Png | Format::Ppm => {
            let bits = if bits > 8 { 16 } else { 8 };
            let s = samples(img, enc, alpha, bits);
            let (w, h) = (img.width, img.height);
            let fmt = if format == Format::Png {
                image::ImageFormat::Png
            } else {
                image::ImageFormat::Pnm
            };
            let alpha = alpha && format == Format::Png;
            let result = match (bits, alpha) {
                (8, false) => image::RgbImage::from_raw(w, h, s.iter().map(|&v| v as u8).collect())
                    .map(|i| i.save_with_format(path, fmt)),
                (8, true) => image::RgbaImage::from_raw(w, h, s.iter().map(|&v| v as u8).collect())
                    .map(|i| i.save_with_format(path, fmt)),
                (_, false) => image::ImageBuffer::<image::Rgb<u16>, Vec<u16>>::from_raw(
                    w,
                    h,
                    s.iter().map(|&v| v as u16).collect(),
                )
                .map(|i| i.save_with_format(path, fmt)),
                (_, true) => image::ImageBuffer::<image::Rgba<u16>, Vec<u16>>::from_raw(
                    w,
                    h,
                    s.iter().map(|&v| v as u16).collect(),
                )
                .map(|i| i.save_with_format(path, fmt)),
            };
            match result {
                Some(Ok(())) => Ok(()),
                Some(Err(e)) => Err(e.to_string()),
                None => Err("image buffer size mismatch".into()),
            }
        }
        Format::Exr => {
            use exr::prelude::*;
            let (w, h) = (img.width as usize, img.height as usize);
            let lin = |v: f32| f16::from_f32(enc.linear(v));
            if alpha {
                write_rgba_file(path, w, h, |x, y| {
                    let p = &img.pixels[y * w + x];
                    (lin(p.rgb.r), lin(p.rgb.g), lin(p.rgb.b), f16::from_f32(1.0 - p.t))
                })
                .map_err(|e| e.to_string())
            } else {
                write_rgb_file(path, w, h, |x, y| {
                    let p = &img.pixels[y * w + x];
                    (lin(p.rgb.r), lin(p.rgb.g), lin(p.rgb.b))
                })
                .map_err(|e| e.to_string())
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn byte(v: f32, enc: &Encoding) -> u32 {
        quantise(enc.encode(v), 8)
    }

    #[test]
    fn srgb_bytes_match_povray() {
        let enc = Encoding {
            working: Curve::Neutral,
            file: Some(Curve::Srgb),
        };
        let cases = [
            (0.0, 0),
            (0.001, 3),
            (0.002, 7),
            (0.0031308, 10),
            (0.01, 25),
            (0.05, 63),
            (0.1, 89),
            (0.2, 124),
            (0.21404, 127),
            (0.5, 188),
            (0.9, 243),
            (1.0, 255),
            (1.5, 255),
        ];
        for (v, b) in cases {
            assert_eq!(byte(v, &enc), b, "value {v}");
        }
        assert_eq!(quantise(enc.encode(0.5), 16), 48192);
        assert_eq!(quantise(enc.encode(0.2), 16), 31754);
        assert_eq!(quantise(enc.encode(0.001), 16), 847);
    }

    #[test]
    fn version_decides_the_gamma_mode() {
        let legacy = LanguageVersion::default();
        let v37 = LanguageVersion {
            number: 370,
            explicit: true,
        };
        assert_eq!(byte(0.5, &Encoding::for_scene(None, legacy, Curve::Srgb)), 128);
        assert_eq!(byte(0.5, &Encoding::for_scene(None, v37, Curve::Srgb)), 188);
        assert_eq!(byte(0.5, &Encoding::for_scene(Some(1.0), legacy, Curve::Srgb)), 188);
        assert_eq!(byte(0.5, &Encoding::for_scene(Some(2.2), v37, Curve::Srgb)), 128);
    }

    #[test]
    fn file_gamma_power_laws() {
        let v37 = LanguageVersion {
            number: 370,
            explicit: true,
        };
        assert_eq!(byte(0.5, &Encoding::for_scene(Some(1.0), v37, Curve::power(1.0))), 128);
        assert_eq!(byte(0.5, &Encoding::for_scene(Some(1.0), v37, Curve::power(2.2))), 186);
        assert_eq!(byte(0.5, &Encoding::for_scene(Some(1.0), v37, Curve::power(1.8))), 174);
    }
}
