//! `height_field { … }`: the grid of 16-bit heights from an image file
//! (palette indices, greys, or red·256 + green of 8-bit colour images, as
//! POV-Ray reads them), a Fractint `pot` file, or a function sampled on a
//! grid; then `water_level`, `smooth` and the object modifiers.

use super::image::{requantise_grey, ImageFile};
use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::images::{FileType, Pixels};
use crate::keywords::Keyword;
use rovray_scene::{Function, HeightField, Object, Shape};
use std::sync::Arc;

/// A grid: columns, rows and heights (row z = 0 first).
type Grid = (usize, usize, Vec<u16>);

impl Parser {
    /// `height_field { … }` (keyword read).
    pub(super) fn parse_height_field(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("height_field")?;
        if let Some(o) = self.object_ident_start()? {
            if !matches!(o.shape, Shape::HeightField(_)) {
                let t = self.next()?;
                return self.expected("'height_field identifier'", t);
            }
            return self.finish_object(o, kw, "height_field");
        }
        let t = self.next()?;
        let (columns, rows, heights) = if t.is_kw(Keyword::Function) {
            self.function_grid(t)?
        } else {
            self.unget(t);
            let file = self.parse_image_file(true)?;
            self.image_grid(&file)
        };
        if columns < 2 || rows < 2 {
            return self.err(kw.span, "height_field images must be at least 2 pixels wide and high.");
        }
        let mut hf = HeightField {
            columns,
            rows,
            heights: Arc::new(heights),
            water_level: 0.0,
            smooth: false,
            hierarchy: true,
        };
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::WaterLevel) => {
                    let w = self.parse_float()?;
                    hf.water_level = if self.version.number < 200 { w / 256.0 } else { w };
                }
                Some(Keyword::Smooth) => hf.smooth = true,
                Some(Keyword::Hierarchy) => hf.hierarchy = self.optional_bool()?,
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        let obj = Object::new(Shape::HeightField(Box::new(hf)), kw.span);
        self.finish_object(obj, kw, "height_field")
    }

    /// `function W, H { … }`: the function (or pigment) sampled at
    /// (column/(W−1), row/(H−1), 0) and stored as 16-bit values, wrapping
    /// as POV-Ray's integer conversion does; image row 0 is the far edge.
    fn function_grid(&mut self, kw: Tok) -> PResult<Grid> {
        let w = (self.parse_float()? + 0.5) as i64;
        self.opt_comma()?;
        let h = (self.parse_float()? + 0.5) as i64;
        if !(2..=65536).contains(&w) || !(2..=65536).contains(&h) {
            return self.err(
                kw.span,
                "height_field function grids must be 2 to 65536 points in each direction.",
            );
        }
        if (w * h) as usize > self.options.limits.max_array_elements {
            return self.err(
                kw.span,
                format!(
                    "a height_field function grid of more than {} points (limit --max-array-elements)",
                    self.options.limits.max_array_elements
                ),
            );
        }
        let f: Function = self.parse_function(kw, true)?;
        let Some(services) = self.options.services.clone() else {
            return Err(self.diag(Diagnostic::unsupported(
                kw.span,
                "height_field functions without a renderer",
            )));
        };
        let (w, h) = (w as usize, h as usize);
        let pigment = f.result_size() == 5;
        let mut heights = vec![0u16; w * h];
        let settings = self.settings_so_far();
        for row in 0..h {
            for col in 0..w {
                let p = [col as f64 / (w - 1) as f64, row as f64 / (h - 1) as f64, 0.0];
                let r = services.0.call_function(&f, &p, &settings);
                heights[(h - 1 - row) * w + col] = if pigment {
                    // Stored as a 16-bit colour image, read back as float
                    // channels, then greyed in double.
                    let c16 = |v: f64| (to_u16(v as f32) as f32 / 65535.0f32) as f64;
                    grey_height(c16(r[0]), c16(r[1]), c16(r[2]))
                } else {
                    to_u16(r[0] as f32)
                };
            }
        }
        Ok((w, h, heights))
    }

    /// The heights of an image file.
    fn image_grid(&self, file: &ImageFile) -> Grid {
        let raw = &file.raw;
        let (w, h) = (raw.width, raw.height);
        if file.kind == FileType::Pot {
            return pot_grid(file);
        }
        let decode = self.channel_decoder(file, super::image::ImageUse::Values);
        let mut heights = vec![0u16; w * h];
        for row in 0..h {
            for col in 0..w {
                let k = row * w + col;
                let v = match &raw.pixels {
                    Pixels::Palette { indices, .. } => indices[k] as u16 * 256,
                    Pixels::Grey {
                        values,
                        max,
                        requantised,
                        ..
                    } => {
                        let mut g = decode(values[k] as f64 / *max as f64);
                        if *requantised {
                            g = requantise_grey(g);
                        }
                        to_u16(g)
                    }
                    // POV-Ray counts float images as 8-bit ones here: red
                    // is the high byte, green the low one.
                    Pixels::Float { values, .. } => {
                        let [r, g] = [0, 1].map(|i| decode(values[k][i] as f64));
                        ((r as f64 * 256.0 + g as f64) * 255.0) as i64 as u16
                    }
                    Pixels::Colour { values, max, .. } => {
                        let m = *max as f64;
                        let [r, g, b] = [0, 1, 2].map(|i| decode(values[k][i] as f64 / m));
                        if *max <= 255 {
                            ((r as f64 * 256.0 + g as f64) * 255.0) as i64 as u16
                        } else {
                            grey_height(r as f64, g as f64, b as f64)
                        }
                    }
                };
                heights[(h - 1 - row) * w + col] = v;
            }
        }
        (w, h, heights)
    }
}

/// POV-Ray's float-to-16-bit conversion: truncation in float, wrapping.
fn to_u16(v: f32) -> u16 {
    (v * 65535.0f32) as i32 as u16
}

/// The height of a colour with more than 8 bits per channel: its grey,
/// computed in double (white gives 65534, the weights summing to just
/// under 1).
fn grey_height(r: f64, g: f64, b: f64) -> u16 {
    ((0.297 * r + 0.589 * g + 0.114 * b) * 65535.0) as i64 as u16
}

/// A Fractint continuous-potential file: a GIF twice as wide as the
/// field, the left half the high bytes and the right half the low bytes.
fn pot_grid(file: &ImageFile) -> Grid {
    let raw = &file.raw;
    let (w, h) = (raw.width / 2, raw.height);
    let Pixels::Palette { indices, .. } = &raw.pixels else {
        return (0, 0, Vec::new());
    };
    let mut heights = vec![0u16; w * h];
    for row in 0..h {
        for col in 0..w {
            let hi = indices[row * raw.width + col] as u16;
            let lo = indices[row * raw.width + col + w] as u16;
            heights[(h - 1 - row) * w + col] = hi * 256 + lo;
        }
    }
    (w, h, heights)
}

#[cfg(test)]
mod tests {
    use super::{grey_height, to_u16};

    #[test]
    fn pigment_heights_are_greys_in_double() {
        let c16 = |v: f32| (to_u16(v) as f32 / 65535.0f32) as f64;
        let h = |r: f32, g: f32, b: f32| grey_height(c16(r), c16(g), c16(b));
        assert_eq!(h(0.5, 0.25, 1.0), 26852);
        assert_eq!(h(1.0, 0.0, 0.0), 19463);
        assert_eq!(h(0.0, 1.0, 0.0), 38600);
        assert_eq!(h(0.0, 0.0, 1.0), 7470);
        assert_eq!(h(1.0, 1.0, 1.0), 65534);
        assert_eq!(h(1.5, 1.5, 1.5), 32766);
        // The float channel rounds up here, so nothing is lost.
        assert_eq!(h(0.749925, 0.749925, 0.749925), 49146);
    }

    #[test]
    fn function_values_wrap_like_povray() {
        assert_eq!(to_u16(0.25), 16383);
        assert_eq!(to_u16(0.5), 32767);
        assert_eq!(to_u16(0.1), 6553);
        assert_eq!(to_u16(1.00001), 65535);
        assert_eq!(to_u16(1.5), 32766);
        assert_eq!(to_u16(-0.5), 32769);
        assert_eq!(to_u16(-0.25), 49153);
        assert_eq!(to_u16(2.5), 32765);
        assert_eq!(to_u16(-1e-6), 0);
    }
}
