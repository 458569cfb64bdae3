//! `text { ttf "file" "string", thickness, offset … }` and
//! `text { internal N "string", … }`: a union of one extruded glyph per
//! character, turned by POV-Ray's tiny automatic rotation before the
//! object modifiers.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::fonts::{self, Charset};
use crate::keywords::Keyword;
use rovray_scene::glam::DVec3;
use rovray_scene::{Csg, CsgOp, Object, Shape, Span, Transform, TransformOp};
use std::path::PathBuf;

/// Where Debian keeps the files identical to POV-Ray's built-in fonts.
const BUILT_IN_FONT_DIRS: [&str; 2] = ["/usr/share/fonts/truetype/povray", "/usr/share/povray-3.7/include"];

/// POV-Ray turns every text object by this much (degrees about x, y, z)
/// "to fix cracks in text that lies along an axis".
const TEXT_ROTATION: f64 = 0.001;

/// Where the font comes from.
enum FontSource {
    /// `ttf "name"`, located like other input files.
    File(String),
    /// `internal N`.
    BuiltIn(i64),
}

impl Parser {
    /// A `text` object (its keyword read).
    pub(super) fn parse_text_object(&mut self, kw: Tok) -> PResult<Object> {
        self.expect_open("text")?;
        if let Some(o) = self.object_ident_start()? {
            return self.finish_object(o, kw, "text");
        }
        let t = self.next()?;
        let font_span = self.peek()?.span;
        let source = match t.keyword() {
            Some(Keyword::Ttf) => FontSource::File(self.parse_raw_string()?),
            Some(Keyword::Internal) => FontSource::BuiltIn(self.parse_float()? as i64),
            _ => return self.expected("'ttf or internal'", t),
        };
        self.opt_comma()?;
        let text = self.parse_string()?;
        self.opt_comma()?;
        let thickness = self.parse_float()?;
        self.opt_comma()?;
        let offset = self.parse_vector()?;

        let bytes = self.read_font(&source, font_span)?;
        // `global_settings { charset }` is not recorded yet: ascii, the default.
        let glyphs = fonts::layout_text(&bytes, &text, thickness, offset, Charset::Ascii)
            .map_err(|m| self.diag(Diagnostic::error(font_span, m)))?;
        let children = glyphs
            .into_iter()
            .map(|(glyph, translation)| {
                let mut o = Object::new(Shape::Glyph { glyph }, kw.span);
                o.apply(
                    TransformOp::Translate(translation),
                    &Transform::translation(translation),
                );
                o
            })
            .collect();
        let mut obj = Object::new(
            Shape::Csg(Csg {
                op: CsgOp::Union,
                children,
                light_group: None,
                placement: None,
            }),
            kw.span,
        );
        let tiny = DVec3::splat(TEXT_ROTATION);
        obj.apply(TransformOp::Rotate(tiny), &Transform::rotation(tiny));
        self.finish_object(obj, kw, "text")
    }

    /// The contents of the font file.
    fn read_font(&mut self, source: &FontSource, span: Span) -> PResult<Vec<u8>> {
        let (path, shown) = match source {
            FontSource::File(name) => {
                let Some(path) = self.find_font(name) else {
                    return Err(self.diag(
                        Diagnostic::error(span, format!("Cannot open font file {name}.")).with_note(format!(
                            "searched the working folder and the library paths: {}",
                            self.options
                                .library_paths
                                .iter()
                                .map(|p| p.display().to_string())
                                .collect::<Vec<_>>()
                                .join(", ")
                        )),
                    ));
                };
                self.access
                    .check_read(&path)
                    .map_err(|m| self.diag(Diagnostic::error(span, m)))?;
                (path, name.clone())
            }
            FontSource::BuiltIn(n) => {
                // Compiled into POV-Ray: not a file the scene reads, so no
                // access check; only the fixed system copies are used.
                let file = fonts::internal_font_file(*n);
                let Some(path) = BUILT_IN_FONT_DIRS
                    .iter()
                    .map(|d| PathBuf::from(d).join(file))
                    .find(|p| p.is_file())
                else {
                    return self.err(
                        span,
                        format!(
                            "The built-in font {file} is not installed (looked in {}).",
                            BUILT_IN_FONT_DIRS.join(", ")
                        ),
                    );
                };
                (path, file.to_string())
            }
        };
        std::fs::read(&path)
            .map_err(|e| self.diag(Diagnostic::error(span, format!("Cannot open font file {shown}: {e}"))))
    }

    /// Locates a font file as POV-Ray does: in the working folder, then in
    /// each library path, trying the name's `.ttf`/`.TTF` variants in each.
    fn find_font(&self, name: &str) -> Option<PathBuf> {
        let candidates = fonts::font_file_candidates(name);
        let dirs = std::iter::once(&self.options.working_dir).chain(self.options.library_paths.iter());
        for dir in dirs {
            for cand in &candidates {
                // An absolute name replaces the folder.
                let p = dir.join(cand);
                if p.is_file() {
                    return Some(p);
                }
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use crate::{parse_text, IoPolicy, ParseOptions};
    use rovray_scene::glam::DVec3;
    use rovray_scene::{CsgOp, Object, Shape};

    const FONTS: &str = "/usr/share/povray-3.7/include";

    fn parse(src: &str, policy: IoPolicy) -> Result<Vec<Object>, String> {
        let options = ParseOptions {
            library_paths: vec![FONTS.into()],
            io_policy: policy,
            ..ParseOptions::default()
        };
        let out = parse_text(src, "test.pov", options);
        out.result.map(|s| s.objects).map_err(|d| d.message)
    }

    fn glyphs(o: &Object) -> &[Object] {
        match &o.shape {
            Shape::Csg(c) if c.op == CsgOp::Union => &c.children,
            other => panic!("not a union: {other:?}"),
        }
    }

    #[test]
    fn one_glyph_per_character_placed_and_turned() {
        if !std::path::Path::new(FONTS).join("timrom.ttf").exists() {
            return;
        }
        let objects = parse(
            "#version 3.7; text { ttf \"timrom\" \"AV\", 1, 0 translate x }",
            IoPolicy::Unrestricted,
        )
        .unwrap();
        let children = glyphs(&objects[0]);
        assert_eq!(children.len(), 2);
        assert!(children.iter().all(|c| matches!(c.shape, Shape::Glyph { .. })));
        // V sits at 0.557 (pen 0.744, kerning −0.187), turned by 0.001° about
        // x, y and z, then moved by the user's translate.
        let t = children[1].transform.as_deref().copied().unwrap();
        let origin = t.point(DVec3::ZERO);
        assert!((origin - DVec3::new(1.557, 0.0, 0.0)).length() < 1e-4);
        assert!(origin.y != 0.0 && origin.z != 0.0);
    }

    #[test]
    fn fonts_are_found_and_may_be_read() {
        if !std::path::Path::new(FONTS).join("timrom.ttf").exists() {
            return;
        }
        // The shipped fonts are links into /usr/share/fonts/truetype/povray.
        let objects = parse(
            "#version 3.7; text { ttf \"timrom.ttf\" \"A\" 1 0 }",
            IoPolicy::Restricted,
        )
        .unwrap();
        assert_eq!(glyphs(&objects[0]).len(), 1);
        let objects = parse(
            "#version 3.7; text { internal 2 \"ab\", 0.5, <0.1, 0, 0> }",
            IoPolicy::Restricted,
        )
        .unwrap();
        assert_eq!(glyphs(&objects[0]).len(), 2);
    }

    #[test]
    fn errors() {
        let e = parse("#version 3.7; text { sphere \"A\" 1 0 }", IoPolicy::Unrestricted).unwrap_err();
        assert!(e.starts_with("Expected 'ttf or internal'"), "{e}");
        let e = parse(
            "#version 3.7; text { ttf \"no such font\" \"A\" 1 0 }",
            IoPolicy::Unrestricted,
        )
        .unwrap_err();
        assert!(e.starts_with("Cannot open font file"), "{e}");
    }
}
