//! Image files read by `image_map`, `bump_map`, `image_pattern` and
//! `height_field`, decoded into the raw form POV-Ray works from: palette
//! indices stay indices (height fields use them as heights), greys stay
//! greys, and the file's own gamma statement is kept, because what each
//! user of the image does with the values differs.
//!
//! PNG and GIF are decoded with the `png` and `gif` crates directly (the
//! `image` crate would expand palettes); TGA, BMP, JPEG, PPM and PGM go
//! through `image`.

use std::io::Cursor;

/// The image file types POV-Ray 3.7 names in scenes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileType {
    /// `gif`.
    Gif,
    /// `tga`.
    Tga,
    /// `iff`.
    Iff,
    /// `ppm`.
    Ppm,
    /// `pgm`.
    Pgm,
    /// `png`.
    Png,
    /// `jpeg`.
    Jpeg,
    /// `tiff`.
    Tiff,
    /// `bmp`.
    Bmp,
    /// `exr`.
    Exr,
    /// `hdr`.
    Hdr,
    /// `sys`: the platform's own format (none on Unix).
    Sys,
    /// `pot`: Fractint's continuous potential files (height fields only).
    Pot,
}

impl FileType {
    /// The type a file name's extension implies, as POV-Ray infers it
    /// (case-insensitively); no extension means the output type, PNG.
    pub fn from_name(name: &str) -> Option<FileType> {
        let file = name.rsplit(['/', '\\']).next().unwrap_or(name);
        let Some((_, ext)) = file.rsplit_once('.') else {
            return Some(FileType::Png);
        };
        Some(match ext.to_ascii_lowercase().as_str() {
            "gif" => FileType::Gif,
            "tga" => FileType::Tga,
            "iff" => FileType::Iff,
            "ppm" => FileType::Ppm,
            "pgm" => FileType::Pgm,
            "png" => FileType::Png,
            "jpg" | "jpeg" => FileType::Jpeg,
            "tif" | "tiff" => FileType::Tiff,
            "bmp" => FileType::Bmp,
            "exr" => FileType::Exr,
            "hdr" => FileType::Hdr,
            _ => return None,
        })
    }

    /// The extension POV-Ray appends when the name as given is not found.
    pub fn extension(self) -> &'static str {
        match self {
            FileType::Gif => ".gif",
            FileType::Tga => ".tga",
            FileType::Iff => ".iff",
            FileType::Ppm => ".ppm",
            FileType::Pgm => ".pgm",
            FileType::Png => ".png",
            FileType::Jpeg => ".jpg",
            FileType::Tiff => ".tif",
            FileType::Bmp => ".bmp",
            FileType::Exr => ".exr",
            FileType::Hdr => ".hdr",
            FileType::Sys => "",
            FileType::Pot => ".pot",
        }
    }

    /// The file type's keyword.
    pub fn keyword(self) -> &'static str {
        match self {
            FileType::Gif => "gif",
            FileType::Tga => "tga",
            FileType::Iff => "iff",
            FileType::Ppm => "ppm",
            FileType::Pgm => "pgm",
            FileType::Png => "png",
            FileType::Jpeg => "jpeg",
            FileType::Tiff => "tiff",
            FileType::Bmp => "bmp",
            FileType::Exr => "exr",
            FileType::Hdr => "hdr",
            FileType::Sys => "sys",
            FileType::Pot => "pot",
        }
    }
}

/// How a file says its values are encoded.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FileGamma {
    /// Stored as sRGB (a PNG `sRGB` chunk).
    Srgb,
    /// Stored as sRGB in 3.7 scenes, taken as-is in older ones (PNG without
    /// a gamma chunk, GIF, TGA, BMP).
    DefaultSrgb,
    /// A PNG `gAMA` chunk: linear = value^(1/g).
    Png(f64),
    /// No statement, and none assumed (PPM, PGM).
    Raw,
    /// Linear light (OpenEXR), converted to the working gamma.
    Linear,
}

/// Decoded pixels, row 0 at the top of the file.
#[derive(Clone, Debug)]
pub enum Pixels {
    /// Palette images: one index per pixel and the palette as RGBA bytes.
    Palette {
        /// Palette index per pixel.
        indices: Vec<u8>,
        /// Entries; alpha from PNG `tRNS` or the GIF transparent index.
        entries: Vec<[u8; 4]>,
    },
    /// Greyscale images, values up to `max`.
    Grey {
        /// Grey value per pixel.
        values: Vec<u16>,
        /// Alpha per pixel (grey+alpha files).
        alpha: Option<Vec<u16>>,
        /// The largest value of the bit depth (255 or 65535, 1/3/15 for
        /// packed PNG greys).
        max: u16,
        /// A ≤8-bit greyscale PNG without alpha, which POV-Ray re-quantises
        /// through an 8-bit grey after decoding.
        requantised: bool,
    },
    /// Floating-point colour images (OpenEXR): linear RGBA, alpha 1 when
    /// the file has none; values may exceed 1.
    Float {
        /// RGBA per pixel.
        values: Vec<[f32; 4]>,
        /// Whether the file has an alpha channel.
        has_alpha: bool,
    },
    /// Colour images.
    Colour {
        /// RGBA per pixel (alpha = `max` when the file has none).
        values: Vec<[u16; 4]>,
        /// Whether the file has an alpha channel.
        has_alpha: bool,
        /// The largest channel value (255 or 65535).
        max: u16,
    },
}

/// An image file decoded.
#[derive(Clone, Debug)]
pub struct RawImage {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// The pixels.
    pub pixels: Pixels,
    /// The file's gamma statement.
    pub gamma: FileGamma,
}

impl RawImage {
    /// Whether the image is a palette image.
    pub fn is_palette(&self) -> bool {
        matches!(self.pixels, Pixels::Palette { .. })
    }
}

/// POV-Ray's message for a file whose contents are not of the named type.
pub const BAD_CONTENTS: &str = "Cannot access data in file.";

/// Decodes `bytes` as `kind`; `Err` carries POV-Ray's explanation.
pub fn decode(kind: FileType, bytes: &[u8]) -> Result<RawImage, String> {
    match kind {
        FileType::Png => decode_png(bytes),
        FileType::Gif | FileType::Pot => decode_gif(bytes),
        FileType::Tga => decode_with_image(bytes, image::ImageFormat::Tga, FileGamma::DefaultSrgb),
        FileType::Bmp => decode_with_image(bytes, image::ImageFormat::Bmp, FileGamma::DefaultSrgb),
        FileType::Jpeg => decode_with_image(bytes, image::ImageFormat::Jpeg, FileGamma::DefaultSrgb),
        FileType::Ppm | FileType::Pgm => decode_with_image(bytes, image::ImageFormat::Pnm, FileGamma::Raw),
        FileType::Exr => decode_exr(bytes),
        other => Err(format!("{} image files are not supported yet", other.keyword())),
    }
}

fn decode_png(bytes: &[u8]) -> Result<RawImage, String> {
    if !bytes.starts_with(b"\x89PNG") {
        return Err("Not a PNG file".into());
    }
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    decoder.set_transformations(png::Transformations::IDENTITY);
    let mut reader = decoder.read_info().map_err(|e| format!("PNG: {e}"))?;
    let size = reader.output_buffer_size().ok_or("PNG: image too large")?;
    let mut buf = vec![0; size];
    let frame = reader.next_frame(&mut buf).map_err(|e| format!("PNG: {e}"))?;
    let info = reader.info();
    let (width, height) = (info.width as usize, info.height as usize);
    let bits = frame.bit_depth as u8 as u32;
    let line = frame.line_size;
    let channels = frame.color_type.samples();
    let sample = |row: usize, i: usize| -> u16 {
        let r = &buf[row * line..];
        match bits {
            16 => u16::from_be_bytes([r[2 * i], r[2 * i + 1]]),
            8 => r[i] as u16,
            b => {
                let per = 8 / b as usize;
                let byte = r[i / per];
                let shift = 8 - b as usize * (i % per + 1);
                ((byte >> shift) & ((1u16 << b) - 1) as u8) as u16
            }
        }
    };
    let max = ((1u32 << bits) - 1) as u16;
    let gamma = if info.srgb.is_some() {
        FileGamma::Srgb
    } else if let Some(g) = info.gama_chunk {
        FileGamma::Png(g.into_value() as f64)
    } else {
        FileGamma::DefaultSrgb
    };
    let mut samples = Vec::with_capacity(width * height * channels);
    for row in 0..height {
        for i in 0..width * channels {
            samples.push(sample(row, i));
        }
    }
    use png::ColorType as C;
    let pixels = match frame.color_type {
        C::Indexed => {
            let pal = info.palette.as_deref().unwrap_or(&[]);
            let trns = info.trns.as_deref().unwrap_or(&[]);
            let entries = pal
                .chunks_exact(3)
                .enumerate()
                .map(|(i, c)| [c[0], c[1], c[2], trns.get(i).copied().unwrap_or(255)])
                .collect();
            Pixels::Palette {
                indices: samples.iter().map(|&v| v as u8).collect(),
                entries,
            }
        }
        C::Grayscale => Pixels::Grey {
            values: samples,
            alpha: None,
            max,
            requantised: bits <= 8,
        },
        C::GrayscaleAlpha => Pixels::Grey {
            values: samples.iter().step_by(2).copied().collect(),
            alpha: Some(samples.iter().skip(1).step_by(2).copied().collect()),
            max,
            requantised: false,
        },
        C::Rgb | C::Rgba => {
            let has_alpha = frame.color_type == C::Rgba;
            let values = samples
                .chunks_exact(channels)
                .map(|c| [c[0], c[1], c[2], if has_alpha { c[3] } else { max }])
                .collect();
            Pixels::Colour { values, has_alpha, max }
        }
    };
    Ok(RawImage {
        width,
        height,
        pixels,
        gamma,
    })
}

fn decode_gif(bytes: &[u8]) -> Result<RawImage, String> {
    if !bytes.starts_with(b"GIF") {
        return Err("File is not in GIF format".into());
    }
    let mut options = gif::DecodeOptions::new();
    options.set_color_output(gif::ColorOutput::Indexed);
    let mut decoder = options.read_info(Cursor::new(bytes)).map_err(|e| format!("GIF: {e}"))?;
    let (width, height) = (decoder.width() as usize, decoder.height() as usize);
    let global = decoder.global_palette().map(|p| p.to_vec());
    let frame = decoder
        .read_next_frame()
        .map_err(|e| format!("GIF: {e}"))?
        .ok_or("GIF: the file has no image")?;
    let pal = frame.palette.clone().or(global).unwrap_or_default();
    let mut entries: Vec<[u8; 4]> = pal.chunks_exact(3).map(|c| [c[0], c[1], c[2], 255]).collect();
    if let Some(t) = frame.transparent {
        if let Some(e) = entries.get_mut(t as usize) {
            e[3] = 0;
        }
    }
    let mut indices = vec![0u8; width * height];
    let (fl, ft, fw) = (frame.left as usize, frame.top as usize, frame.width as usize);
    for (k, &ix) in frame.buffer.iter().enumerate() {
        let (x, y) = (fl + k % fw, ft + k / fw);
        if x < width && y < height {
            indices[y * width + x] = ix;
        }
    }
    Ok(RawImage {
        width,
        height,
        pixels: Pixels::Palette { indices, entries },
        gamma: FileGamma::DefaultSrgb,
    })
}

/// An OpenEXR file's first layer, as linear float RGBA.
fn decode_exr(bytes: &[u8]) -> Result<RawImage, String> {
    use exr::prelude::*;
    struct Buffer {
        width: usize,
        values: Vec<[f32; 4]>,
        has_alpha: bool,
    }
    let image = read()
        .no_deep_data()
        .largest_resolution_level()
        .rgba_channels(
            |size, channels: &RgbaChannels| Buffer {
                width: size.width(),
                values: vec![[0.0; 4]; size.width() * size.height()],
                has_alpha: channels.3.is_some(),
            },
            |b: &mut Buffer, at, (r, g, bl, a): (f32, f32, f32, f32)| {
                let w = b.width;
                b.values[at.y() * w + at.x()] = [r, g, bl, a];
            },
        )
        .first_valid_layer()
        .all_attributes()
        .non_parallel()
        .from_buffered(Cursor::new(bytes))
        .map_err(|e| e.to_string())?;
    let size = image.layer_data.size;
    let b = image.layer_data.channel_data.pixels;
    Ok(RawImage {
        width: size.width(),
        height: size.height(),
        pixels: Pixels::Float {
            values: b.values,
            has_alpha: b.has_alpha,
        },
        gamma: FileGamma::Linear,
    })
}

fn decode_with_image(bytes: &[u8], format: image::ImageFormat, gamma: FileGamma) -> Result<RawImage, String> {
    let img = image::load_from_memory_with_format(bytes, format).map_err(|e| e.to_string())?;
    let (width, height) = (img.width() as usize, img.height() as usize);
    use image::DynamicImage as D;
    let pixels = match img {
        D::ImageLuma8(g) => Pixels::Grey {
            values: g.into_raw().into_iter().map(u16::from).collect(),
            alpha: None,
            max: 255,
            requantised: false,
        },
        D::ImageLuma16(g) => Pixels::Grey {
            values: g.into_raw(),
            alpha: None,
            max: 65535,
            requantised: false,
        },
        D::ImageLumaA8(g) => {
            let raw = g.into_raw();
            Pixels::Grey {
                values: raw.iter().step_by(2).map(|&v| v as u16).collect(),
                alpha: Some(raw.iter().skip(1).step_by(2).map(|&v| v as u16).collect()),
                max: 255,
                requantised: false,
            }
        }
        other => {
            let has_alpha = other.color().has_alpha();
            if other.color().bytes_per_pixel() / other.color().channel_count() > 1 {
                let values = other.to_rgba16().pixels().map(|p| p.0).collect();
                Pixels::Colour {
                    values,
                    has_alpha,
                    max: 65535,
                }
            } else {
                let values = other.to_rgba8().pixels().map(|p| p.0.map(u16::from)).collect();
                Pixels::Colour {
                    values,
                    has_alpha,
                    max: 255,
                }
            }
        }
    };
    Ok(RawImage {
        width,
        height,
        pixels,
        gamma,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn types_come_from_extensions() {
        assert_eq!(FileType::from_name("a/b.PNG"), Some(FileType::Png));
        assert_eq!(FileType::from_name("x.jpeg"), Some(FileType::Jpeg));
        assert_eq!(FileType::from_name("noext"), Some(FileType::Png));
        assert_eq!(FileType::from_name("m.pot"), None);
    }

    #[test]
    fn palette_pngs_keep_their_indices() {
        let Ok(bytes) = std::fs::read("/usr/share/povray-3.7/include/test.png") else {
            return; // povray-includes not installed
        };
        let img = decode(FileType::Png, &bytes).expect("decodes");
        assert_eq!((img.width, img.height), (320, 200));
        let Pixels::Palette { indices, entries } = &img.pixels else {
            panic!("a palette image");
        };
        assert!(indices.iter().all(|&i| (i as usize) < entries.len()));
        assert!(indices.iter().any(|&i| i > 1), "4-bit indices unpacked");
    }

    #[test]
    fn wrong_contents_are_reported() {
        assert_eq!(decode(FileType::Png, b"GIF89a").unwrap_err(), "Not a PNG file");
        assert!(decode(FileType::Gif, b"\x89PNG").is_err());
    }
}
