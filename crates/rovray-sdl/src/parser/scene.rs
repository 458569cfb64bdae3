//! The top level of a scene file, values declared from scene keywords, and
//! recovery after features rovray does not support yet.

use super::objects::is_object_keyword;
use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::{Diagnostic, Kind};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::lower::lower_object;
use crate::value::{Num, Value};
use rovray_scene::{FileId, Object, Scene};
use std::rc::Rc;

impl Parser {
    /// Parses the main file whose cursor is open and returns the scene.
    pub(super) fn run_file(&mut self, _file: FileId) -> PResult<Scene> {
        self.predeclare();
        loop {
            let depth = self.nesting();
            // Directives run inside next(), so its unsupported features are caught here too.
            let step = self.next().and_then(|t| {
                if t.kind == TokenKind::Eof {
                    return Ok(false);
                }
                self.top_level_item(t).map(|_| true)
            });
            match step {
                Ok(true) => {}
                Ok(false) => {
                    if let Some(open) = self.conds.last() {
                        return self.err(open.span, "End of file reached but #end expected.");
                    }
                    break;
                }
                Err(d) if d.kind == Kind::Unsupported => {
                    self.unsupported.push(*d);
                    self.resync(depth)?;
                }
                Err(d) => return Err(d),
            }
        }
        let mut scene = std::mem::take(&mut self.scene);
        scene.version = self.version;
        scene.settings.noise_generator = self.effective_noise_generator();
        if self.uses_splines {
            self.warn(
                rovray_scene::Span::default(),
                "This rendering uses the following experimental feature(s): spline. The design and implementation \
                 of these features is likely to change in future versions of POV-Ray.",
            );
        }
        if scene.objects.is_empty() && scene.lights.is_empty() && self.unsupported.is_empty() {
            self.warn(rovray_scene::Span::default(), "No objects in scene.");
        }
        Ok(scene)
    }

    /// Skips tokens (still running directives) until the bracket nesting is
    /// back to `depth`.
    pub(super) fn resync(&mut self, depth: super::stream::Nesting) -> PResult<()> {
        self.while_skipping(|p| {
            while p.brace_depth > depth.braces || p.group_depth > depth.groups {
                let t = p.next()?;
                if t.kind == TokenKind::Eof {
                    p.unget(t);
                    break;
                }
            }
            Ok(())
        })
    }

    fn predeclare(&mut self) {
        let o = self.options.clone();
        let values = [
            ("image_width", o.width as f64),
            ("image_height", o.height as f64),
            ("frame_number", o.frames.0),
            ("initial_frame", o.frames.1),
            ("final_frame", o.frames.2),
            ("initial_clock", o.clocks.0),
            ("final_clock", o.clocks.1),
            ("clock_delta", o.clocks.2),
        ];
        for (name, v) in values {
            let sym = self.interner.intern(name);
            self.scopes.set_global(sym, Value::Num(Num::float(v)));
        }
        for (name, v) in &o.declares {
            let sym = self.interner.intern(name);
            self.scopes.set_global(sym, Value::Num(Num::float(*v)));
        }
    }

    fn top_level_item(&mut self, t: Tok) -> PResult<()> {
        use Keyword::*;
        match t.kind {
            TokenKind::Keyword(k) if is_object_keyword(k) => {
                self.unget(t);
                let o = self.parse_object()?;
                self.add_object(o)
            }
            TokenKind::Keyword(Camera) => {
                if self.camera_seen {
                    self.warn(t.span, "More than one camera in scene. Ignoring previous camera(s).");
                }
                self.camera_seen = true;
                self.scene.camera = self.parse_camera(t)?;
                Ok(())
            }
            TokenKind::Keyword(GlobalSettings) => self.parse_global_settings(t),
            TokenKind::Keyword(Background) => self.parse_background(t),
            TokenKind::Keyword(Default) => self.default_directive(),
            TokenKind::Keyword(SkySphere) => self.sky_sphere_statement(t),
            TokenKind::Keyword(Fog) => {
                let fog = self.parse_fog()?;
                self.scene.fogs.push(fog);
                Ok(())
            }
            TokenKind::Keyword(Rainbow) => {
                let r = self.parse_rainbow(t)?;
                self.scene.rainbows.push(r);
                Ok(())
            }
            TokenKind::Keyword(Media) => {
                let m = self.parse_media()?;
                self.scene.atmosphere.push(m);
                Ok(())
            }
            TokenKind::Keyword(k @ (Photons | Radiosity)) => self.skip_unsupported_block(t, k.as_str()),
            TokenKind::Keyword(MaxTraceLevel) => {
                self.warn(t.span, "max_trace_level belongs in global_settings.");
                self.scene.settings.max_trace_level = (self.parse_float()? as i64).clamp(1, 256) as u32;
                Ok(())
            }
            TokenKind::Keyword(k @ (Declare | Include | Version)) => {
                self.warn(t.span, format!("Should have '#' before '{}'.", k.as_str()));
                self.directive(k, t)
            }
            TokenKind::Ident(sym) => match self.scopes.lookup(sym).cloned() {
                Some(Value::Object(o)) => self.add_object((*o).clone()),
                _ => self.expected("'object or directive'", t),
            },
            _ => self.expected("'object or directive'", t),
        }
    }

    /// Finishes an object (default textures, inheritance) and adds it and
    /// the light sources inside it to the scene.
    fn add_object(&mut self, o: Object) -> PResult<()> {
        self.check_object_depth(&o)?;
        let default = Rc::new(self.defaults.texture());
        let (object, lights) = lower_object(o, &default, &mut self.light_groups);
        self.scene.lights.extend(lights);
        if let Some(object) = object {
            self.scene.objects.push(object);
        }
        Ok(())
    }

    /// A value declared from a scene keyword (`#declare P = pigment { … }`).
    pub(super) fn parse_scene_value(&mut self, t: Tok) -> PResult<Value> {
        use Keyword::*;
        let Some(k) = t.keyword() else {
            return self.expected("'RValue to declare'", t);
        };
        Ok(match k {
            _ if is_object_keyword(k) => Value::Object(Rc::new(self.parse_object()?)),
            Texture => {
                self.next()?;
                Value::Texture(Rc::new(self.parse_layered_textures()?))
            }
            Pigment => {
                self.next()?;
                self.expect_open("pigment")?;
                let base = self.defaults.pigment.clone();
                Value::Pigment(Rc::new(self.parse_pigment_body(base)?))
            }
            Finish => {
                self.next()?;
                self.expect_open("finish")?;
                let base = self.defaults.finish.clone();
                Value::Finish(Rc::new(self.parse_finish_body(base)?))
            }
            Interior => {
                self.next()?;
                self.expect_open("interior")?;
                Value::Interior(Rc::new(self.parse_interior_body(rovray_scene::Interior::default())?))
            }
            Camera => {
                let kw = self.next()?;
                Value::Camera(Rc::new(self.parse_camera(kw)?))
            }
            ColorMap => {
                self.next()?;
                Value::ColourMap(Rc::new(self.parse_colour_map()?))
            }
            Transform => {
                self.next()?;
                Value::Transform(Rc::new(self.parse_transform_value()?))
            }
            Normal => {
                self.next()?;
                self.expect_open("normal")?;
                let base = self.defaults.normal.clone();
                Value::Normal(Rc::new(self.parse_normal_body(base)?))
            }
            SkySphere => {
                self.next()?;
                Value::SkySphere(Rc::new(self.parse_sky_sphere()?))
            }
            Fog => {
                self.next()?;
                Value::Fog(Rc::new(self.parse_fog()?))
            }
            Rainbow => {
                let kw = self.next()?;
                Value::Rainbow(Rc::new(self.parse_rainbow(kw)?))
            }
            Function => {
                let kw = self.next()?;
                Value::Function(std::sync::Arc::new(self.parse_function(kw, true)?))
            }
            Material => {
                self.next()?;
                self.expect_open("material")?;
                Value::Material(Rc::new(self.parse_material_body(crate::value::Material::default())?))
            }
            Media => {
                self.next()?;
                Value::Media(Rc::new(self.parse_media()?))
            }
            Density => {
                self.next()?;
                Value::Pigment(Rc::new(self.parse_density()?))
            }
            Spline => {
                self.next()?;
                Value::Spline(Rc::new(self.parse_spline()?))
            }
            PigmentMap | NormalMap | TextureMap | SlopeMap | DensityMap => {
                self.next()?;
                return self.unsupported_value(t, k.as_str());
            }
            _ => return self.expected("'RValue to declare'", t),
        })
    }

    /// The noise generator in effect: `global_settings`' if given, else the
    /// version's default.
    pub(super) fn effective_noise_generator(&self) -> u8 {
        let legacy_noise = !self.version.has(rovray_scene::Behaviour::NoiseGenerator2);
        self.noise_generator.unwrap_or(if legacy_noise { 1 } else { 2 })
    }

    /// The global settings so far, for functions called while parsing.
    pub(super) fn settings_so_far(&self) -> rovray_scene::GlobalSettings {
        let mut s = self.scene.settings.clone();
        s.noise_generator = self.effective_noise_generator();
        s
    }

    /// Consumes `[( … )] [{ … }]` after an unsupported value keyword and
    /// reports it.
    pub(super) fn unsupported_value<T>(&mut self, t: Tok, what: &str) -> PResult<T> {
        self.while_skipping(|p| p.skip_value_body())?;
        Err(self.diag(Diagnostic::unsupported(t.span, what)))
    }

    /// Skips `[( … )] [{ … }]`.
    fn skip_value_body(&mut self) -> PResult<()> {
        if self.accept(Punct::LParen)? {
            let mut depth = 1;
            while depth > 0 {
                let x = self.next()?;
                match x.kind {
                    TokenKind::Punct(Punct::LParen) => depth += 1,
                    TokenKind::Punct(Punct::RParen) => depth -= 1,
                    TokenKind::Eof => return self.expected("')'", x),
                    _ => {}
                }
            }
        }
        if self.accept(Punct::LBrace)? {
            self.skip_balanced()?;
        }
        Ok(())
    }
}
