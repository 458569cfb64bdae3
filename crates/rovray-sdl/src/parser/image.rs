//! Image files in scenes: the `[TYPE] "file" [gamma G] [premultiplied B]`
//! head that `image_map`, `bump_map`, `image_pattern` and `height_field`
//! share, the file search, and the `image_map { }` block with the
//! conversion of decoded pixels into colours under POV-Ray 3.7's gamma
//! rules.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::images::{self, FileGamma, FileType, Pixels, RawImage};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use rovray_scene::{ImageData, ImageMap, MapType as Mapping, Rgbft, Span};
use std::path::PathBuf;
use std::sync::Arc;

/// A `gamma` given after the file name.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum GammaSpec {
    /// `gamma srgb`.
    Srgb,
    /// `gamma G`: linear = value^G.
    Power(f64),
}

/// The head of an image block, read and decoded.
pub(super) struct ImageFile {
    /// The decoded file.
    pub raw: RawImage,
    /// `gamma`, when given.
    pub gamma: Option<GammaSpec>,
    /// `premultiplied`, when given.
    pub premultiplied: Option<bool>,
    /// The file type (`pot` matters to height fields).
    pub kind: FileType,
}

/// What an image block is for (the gamma rules differ).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum ImageUse {
    /// `image_map`: colours converted to the working gamma.
    Colours,
    /// `bump_map`, `image_pattern`: values taken as stored unless `gamma`
    /// is given.
    Values,
}

/// The sRGB transfer function, decoding.
pub(super) fn srgb_decode(v: f64) -> f64 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

fn file_type_keyword(k: Keyword) -> Option<FileType> {
    use Keyword::*;
    Some(match k {
        Gif => FileType::Gif,
        Tga => FileType::Tga,
        Iff => FileType::Iff,
        Ppm => FileType::Ppm,
        Pgm => FileType::Pgm,
        Png => FileType::Png,
        Jpeg => FileType::Jpeg,
        Tiff => FileType::Tiff,
        Bmp => FileType::Bmp,
        Exr => FileType::Exr,
        Hdr => FileType::Hdr,
        Sys => FileType::Sys,
        Pot => FileType::Pot,
        _ => return None,
    })
}

impl Parser {
    /// `[TYPE] "file" [gamma G] [premultiplied B]`, the file read and
    /// decoded; `pot` files only where `allow_pot`, function images are the
    /// caller's business.
    pub(super) fn parse_image_file(&mut self, allow_pot: bool) -> PResult<ImageFile> {
        let t = self.next()?;
        let named = t.keyword().and_then(file_type_keyword);
        if named.is_none() {
            self.unget(t);
        }
        if named == Some(FileType::Pot) && !allow_pot {
            return self.err(t.span, "File type not supported here.");
        }
        let name_span = self.peek()?.span;
        let name = self.parse_string()?;
        let kind = match named {
            Some(k) => k,
            None => match FileType::from_name(&name) {
                Some(k) => k,
                None => {
                    return self.err(name_span, "Could not determine valid image file type from extension.");
                }
            },
        };
        if kind == FileType::Sys {
            return self.err(name_span, "This platform has not defined a SYS file type.");
        }
        let (mut gamma, mut premultiplied) = (None, None);
        loop {
            let t = self.next()?;
            match t.keyword() {
                Some(Keyword::Gamma) if gamma.is_none() => gamma = Some(self.parse_image_gamma(t)?),
                Some(Keyword::Premultiplied) if premultiplied.is_none() => premultiplied = Some(self.optional_bool()?),
                _ => {
                    self.unget(t);
                    break;
                }
            }
        }
        let raw = self.read_image(kind, &name, name_span)?;
        Ok(ImageFile {
            raw,
            gamma,
            premultiplied,
            kind,
        })
    }

    fn parse_image_gamma(&mut self, kw: Tok) -> PResult<GammaSpec> {
        if self.accept_kw(Keyword::Srgb)?.is_some() {
            return Ok(GammaSpec::Srgb);
        }
        let g = self.parse_float()?;
        if g <= 0.0 {
            return self.err(kw.span, "gamma value must be positive.");
        }
        if g < 1.0 && self.gamma_handling() {
            self.warn(
                kw.span,
                format!("Suspicious value {g} specified for gamma. Did you mean {}?", 1.0 / g),
            );
        }
        Ok(GammaSpec::Power(g))
    }

    /// Whether the scene has gamma handling at all: 3.7 scenes always,
    /// older ones only with `assumed_gamma`.
    fn gamma_handling(&self) -> bool {
        self.version.number >= 370 || self.scene.settings.assumed_gamma.is_some()
    }

    /// Finds, checks and decodes an image file.
    fn read_image(&mut self, kind: FileType, name: &str, span: Span) -> PResult<RawImage> {
        if !matches!(
            kind,
            FileType::Png
                | FileType::Gif
                | FileType::Pot
                | FileType::Tga
                | FileType::Bmp
                | FileType::Jpeg
                | FileType::Ppm
                | FileType::Pgm
                | FileType::Exr
        ) {
            return Err(self.diag(Diagnostic::unsupported(
                span,
                &format!("the {} image format", kind.keyword()),
            )));
        }
        let Some(path) = self.find_image(name, kind) else {
            return Err(
                self.diag(Diagnostic::error(span, "Cannot open file.").with_note(format!(
                    "Cannot find file '{name}', even after trying to append file type extension."
                ))),
            );
        };
        self.access
            .check_read(&path)
            .map_err(|m| self.diag(Diagnostic::error(span, m)))?;
        let bytes =
            std::fs::read(&path).map_err(|e| self.diag(Diagnostic::error(span, format!("Cannot open file: {e}"))))?;
        images::decode(kind, &bytes).map_err(|m| self.diag(Diagnostic::error(span, images::BAD_CONTENTS).with_note(m)))
    }

    /// Locates an image as POV-Ray does: the working folder, then the
    /// library paths, each with the name as given and with the type's
    /// extension appended.
    fn find_image(&self, name: &str, kind: FileType) -> Option<PathBuf> {
        let with_ext = format!("{name}{}", kind.extension());
        let dirs = std::iter::once(&self.options.working_dir).chain(self.options.library_paths.iter());
        for dir in dirs {
            for cand in [name, with_ext.as_str()] {
                let p = dir.join(cand);
                if p.is_file() {
                    return Some(p);
                }
            }
        }
        None
    }

    /// An image block (`image_map`, `bump_map`, `image_pattern`) after its
    /// keyword: the file head and the mapping settings. `bump_size` is
    /// handed back for bump maps.
    pub(super) fn parse_image_block(&mut self, kw: Tok, usage: ImageUse) -> PResult<(ImageMap, Option<f64>)> {
        self.image_block_with(kw, usage, None)
    }

    /// `material_map { FILE … texture { } … }` after its keyword: the image
    /// and its mapping, and the textures it numbers.
    pub(super) fn parse_material_map(&mut self, kw: Tok) -> PResult<(ImageMap, Vec<rovray_scene::Texture>)> {
        let mut textures = Vec::new();
        let (map, _) = self.image_block_with(kw, ImageUse::Values, Some(&mut textures))?;
        if map.image.indices.is_none() {
            return Err(self.diag(Diagnostic::unsupported(
                kw.span,
                "material_map with a non-palette image",
            )));
        }
        Ok((map, textures))
    }

    fn image_block_with(
        &mut self,
        kw: Tok,
        usage: ImageUse,
        mut textures: Option<&mut Vec<rovray_scene::Texture>>,
    ) -> PResult<(ImageMap, Option<f64>)> {
        let block = kw.keyword().map_or("image_map", |k| k.as_str());
        self.expect_open(block)?;
        let t = self.next()?;
        if t.is_kw(Keyword::Function) {
            return Err(self.diag(Diagnostic::unsupported(t.span, &format!("{block} {{ function }}"))));
        }
        self.unget(t);
        let file = self.parse_image_file(false)?;
        let is_image_map = kw.is_kw(Keyword::ImageMap);
        let mut filter_all = None;
        let mut transmit_all = None;
        let mut registers: Vec<(usize, bool, f32)> = Vec::new();
        let mut settings = ImageMap::new(Arc::new(ImageData {
            width: 0,
            height: 0,
            colours: Vec::new(),
            indices: None,
            has_alpha: false,
        }));
        let mut bump_size = None;
        loop {
            let t = self.next()?;
            use Keyword::*;
            match t.kind {
                TokenKind::Punct(Punct::RBrace) if textures.as_deref().is_some_and(|l| l.is_empty()) => {
                    return self.expected("'texture'", t);
                }
                TokenKind::Punct(Punct::RBrace) => break,
                TokenKind::Keyword(Once) => settings.once = true,
                TokenKind::Keyword(Interpolate) => {
                    let n = self.parse_float()? as i64;
                    if is_image_map && !(2..=4).contains(&n) {
                        return self.err(t.span, "Invalid interpolate value.");
                    }
                    settings.interpolate = if (2..=4).contains(&n) { n as u8 } else { 0 };
                }
                TokenKind::Keyword(MapType) => {
                    let n = self.parse_float()? as i64;
                    settings.map_type = match n {
                        1 => Mapping::Spherical,
                        2 => Mapping::Cylindrical,
                        5 => Mapping::Torus,
                        0 => Mapping::Planar,
                        _ if is_image_map => return self.err(t.span, "Invalid map_type value."),
                        _ => Mapping::Planar,
                    };
                }
                TokenKind::Keyword(UseColor) => settings.use_index = false,
                TokenKind::Keyword(UseIndex) => settings.use_index = true,
                TokenKind::Keyword(UseAlpha) => settings.use_alpha = true,
                TokenKind::Keyword(Repeat) => {
                    let v = self.parse_vector()?;
                    if v.x <= 0.0 || v.y <= 0.0 {
                        return self.err(t.span, "Zero or Negative Image Repeat Vector.");
                    }
                    settings.repeat = [v.x, v.y];
                }
                TokenKind::Keyword(Offset) => {
                    let v = self.parse_vector()?;
                    settings.offset = [v.x, v.y];
                }
                TokenKind::Keyword(Texture) if textures.is_some() => {
                    self.expect_open("texture")?;
                    let tex = self.parse_texture_body()?;
                    if let Some(list) = textures.as_deref_mut() {
                        list.push(tex);
                    }
                }
                TokenKind::Keyword(BumpSize) if usage == ImageUse::Values => {
                    bump_size = Some(self.parse_float()?);
                }
                TokenKind::Keyword(k @ (Filter | Transmit)) if is_image_map => {
                    let is_filter = k == Filter;
                    if self.accept_kw(All)?.is_some() {
                        let v = self.parse_float()? as f32;
                        if is_filter {
                            filter_all = Some(v);
                        } else {
                            transmit_all = Some(v);
                        }
                    } else {
                        let reg = self.parse_float()?;
                        self.opt_comma()?;
                        let v = self.parse_float()? as f32;
                        let Pixels::Palette { entries, .. } = &file.raw.pixels else {
                            return self.err(
                                t.span,
                                format!("Keyword '{}' cannot be used with non color-mapped image.", k.as_str()),
                            );
                        };
                        let i = (reg + 0.01) as i64;
                        if i < 0 || i as usize >= entries.len() {
                            let which = if is_filter { "FILTER" } else { "TRANSMIT" };
                            return self.err(t.span, format!("{which} color register value out of range."));
                        }
                        registers.push((i as usize, is_filter, v));
                    }
                }
                TokenKind::Keyword(Gamma | Premultiplied) => return self.no_matching(block, t),
                _ => return self.no_matching(block, t),
            }
        }
        let mut data = self.image_colours(&file, usage);
        if let Some(f) = file.premultiplied {
            settings.premultiplied = f;
        }
        apply_filter_transmit(&mut data, &file.raw, filter_all, transmit_all, &registers);
        settings.image = Arc::new(data);
        Ok((settings, bump_size))
    }

    /// The image's pixels as float colours for `usage`.
    pub(super) fn image_colours(&self, file: &ImageFile, usage: ImageUse) -> ImageData {
        let decode = self.channel_decoder(file, usage);
        let raw = &file.raw;
        let n = raw.width * raw.height;
        let mut colours = Vec::with_capacity(n);
        let mut indices = None;
        let has_alpha;
        match &raw.pixels {
            Pixels::Palette { indices: ix, entries } => {
                let pal: Vec<Rgbft> = entries
                    .iter()
                    .map(|e| {
                        let c = |v: u8| decode(v as f64 / 255.0);
                        Rgbft::new(c(e[0]), c(e[1]), c(e[2]), 0.0, 1.0 - e[3] as f32 / 255.0)
                    })
                    .collect();
                colours.extend(ix.iter().map(|&i| pal.get(i as usize).copied().unwrap_or_default()));
                has_alpha = entries.iter().any(|e| e[3] != 255);
                indices = Some(ix.clone());
            }
            Pixels::Grey {
                values,
                alpha,
                max,
                requantised,
            } => {
                let m = *max as f64;
                for (k, &v) in values.iter().enumerate() {
                    let mut g = decode(v as f64 / m);
                    if *requantised {
                        g = requantise_grey(g);
                    }
                    let t = alpha.as_ref().map_or(0.0, |a| 1.0 - (a[k] as f64 / m) as f32);
                    colours.push(Rgbft::new(g, g, g, 0.0, t));
                }
                has_alpha = alpha.is_some();
            }
            Pixels::Float { values, has_alpha: a } => {
                for v in values {
                    let t = if *a { 1.0 - v[3] } else { 0.0 };
                    let c = |x: f32| decode(x as f64);
                    colours.push(Rgbft::new(c(v[0]), c(v[1]), c(v[2]), 0.0, t));
                }
                has_alpha = *a;
            }
            Pixels::Colour {
                values,
                has_alpha: a,
                max,
            } => {
                let m = *max as f64;
                for v in values {
                    let t = if *a { 1.0 - (v[3] as f64 / m) as f32 } else { 0.0 };
                    colours.push(Rgbft::new(
                        decode(v[0] as f64 / m),
                        decode(v[1] as f64 / m),
                        decode(v[2] as f64 / m),
                        0.0,
                        t,
                    ));
                }
                has_alpha = *a;
            }
        }
        ImageData {
            width: raw.width,
            height: raw.height,
            colours,
            indices,
            has_alpha,
        }
    }

    /// Maps a stored channel value in [0, 1] to the colour value POV-Ray
    /// works with.
    pub(super) fn channel_decoder(&self, file: &ImageFile, usage: ImageUse) -> Box<dyn Fn(f64) -> f32> {
        let v37 = self.version.number >= 370;
        let assumed = self.scene.settings.assumed_gamma.map(|g| g as f64);
        if !v37 && assumed.is_none() {
            // No gamma handling at all, except an explicit decode.
            return match file.gamma {
                Some(GammaSpec::Power(g)) if usage == ImageUse::Colours => Box::new(move |v| v.powf(g) as f32),
                _ => Box::new(|v| v as f32),
            };
        }
        let working = assumed.unwrap_or(1.0);
        let to_working = move |lin: f64| -> f32 {
            if (working - 1.0).abs() < 1e-9 {
                lin as f32
            } else {
                lin.max(0.0).powf(1.0 / working) as f32
            }
        };
        let linearise: Box<dyn Fn(f64) -> f64> = match (file.gamma, usage) {
            (Some(GammaSpec::Srgb), _) => Box::new(srgb_decode),
            (Some(GammaSpec::Power(g)), _) => Box::new(move |v: f64| v.powf(g)),
            (None, ImageUse::Values) => return Box::new(|v| v as f32),
            (None, ImageUse::Colours) => match file.raw.gamma {
                FileGamma::Srgb => Box::new(srgb_decode),
                FileGamma::DefaultSrgb if v37 => Box::new(srgb_decode),
                FileGamma::DefaultSrgb | FileGamma::Raw => return Box::new(|v| v as f32),
                FileGamma::Linear => Box::new(|v: f64| v),
                FileGamma::Png(g) => Box::new(move |v: f64| v.powf(1.0 / g)),
            },
        };
        if usage == ImageUse::Values {
            return Box::new(move |v| linearise(v) as f32);
        }
        Box::new(move |v| to_working(linearise(v)))
    }
}

/// POV-Ray stores ≤8-bit grey PNGs as an 8-bit grey of the decoded value,
/// computed with float weights that sum to just under 1.
pub(super) fn requantise_grey(d: f32) -> f32 {
    let g = (0.297f32 * d + 0.589f32 * d) + 0.114f32 * d;
    let stored = (g * 255.0f32) as i32;
    stored.clamp(0, 255) as f32 / 255.0
}

/// `filter all`, `transmit all` (added to every pixel, or replacing every
/// palette entry's value) and `filter I, F` / `transmit I, T`.
fn apply_filter_transmit(
    data: &mut ImageData,
    raw: &RawImage,
    filter_all: Option<f32>,
    transmit_all: Option<f32>,
    registers: &[(usize, bool, f32)],
) {
    let palette = raw.is_palette();
    let indices = data.indices.clone();
    for (k, c) in data.colours.iter_mut().enumerate() {
        if let Some(f) = filter_all {
            c.f = if palette { f } else { c.f + f };
        }
        if let Some(t) = transmit_all {
            c.t = if palette { t } else { c.t + t };
        }
        if let Some(ix) = &indices {
            for &(i, is_filter, v) in registers {
                if ix[k] as usize == i {
                    if is_filter {
                        c.f = v;
                    } else {
                        c.t = v;
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::requantise_grey;
    use crate::{parse_text, ParseOptions};

    const INCLUDES: &str = "/usr/share/povray-3.7/include";

    /// The first error's message for a scene with one plane using `pigment`.
    fn error_of(pigment: &str) -> String {
        let src = format!("#version 3.7; plane {{ z, 0 pigment {{ {pigment} }} }}");
        let options = ParseOptions {
            library_paths: vec![INCLUDES.into()],
            ..ParseOptions::default()
        };
        match parse_text(&src, "t.pov", options).result {
            Ok(_) => String::new(),
            Err(d) => d.message,
        }
    }

    #[test]
    fn image_map_errors_are_povrays() {
        assert!(
            std::path::Path::new(INCLUDES).join("test.png").is_file(),
            "povray-includes is needed"
        );
        assert_eq!(error_of(r#"image_map { png "test.png" }"#), "");
        assert_eq!(error_of(r#"image_map { png "nonexist.png" }"#), "Cannot open file.");
        assert_eq!(
            error_of(r#"image_map { "test.xyz" }"#),
            "Could not determine valid image file type from extension."
        );
        assert_eq!(
            error_of(r#"image_map { pot "mtmand.pot" }"#),
            "File type not supported here."
        );
        assert_eq!(
            error_of(r#"image_map { png "test.png" interpolate 1 }"#),
            "Invalid interpolate value."
        );
        assert_eq!(
            error_of(r#"image_map { png "test.png" map_type 3 }"#),
            "Invalid map_type value."
        );
        assert_eq!(
            error_of(r#"image_map { png "Mount1.png" filter 1, 0.5 }"#),
            "Keyword 'filter' cannot be used with non color-mapped image."
        );
        assert_eq!(
            error_of(r#"image_map { png "test.png" transmit 99, 0.5 }"#),
            "TRANSMIT color register value out of range."
        );
        assert_eq!(
            error_of(r#"image_map { png "test.png" repeat <0, 1> }"#),
            "Zero or Negative Image Repeat Vector."
        );
        // A PNG read as a GIF is reported as a bad file.
        assert_eq!(
            error_of(r#"image_map { gif "test.png" }"#),
            "Cannot access data in file."
        );
    }

    #[test]
    fn grey_pngs_lose_a_step_on_some_values() {
        let q = |v: u32| (requantise_grey(v as f32 / 255.0) * 255.0).round() as u32;
        assert_eq!(q(3), 2);
        assert_eq!(q(5), 4);
        assert_eq!(q(10), 9);
        assert_eq!(q(200), 199);
        for v in [0, 37, 64, 128, 255] {
            assert_eq!(q(v), v);
        }
        let lower = (0..256).filter(|&v| q(v) != v).count();
        assert_eq!(lower, 84);
    }
}
