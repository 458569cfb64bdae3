//! `light_source { }`: keywords are applied in the order written, as in
//! POV-Ray (a transformation moves only what was set before it; the last of
//! `spotlight`, `cylinder` and `shadowless` decides the type).

use super::stream::Tok;
use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{AreaLight, LightKind, LightSource, Object, Rgb, Shape, Transform, TransformOp};

impl Parser {
    /// `light_source { position, colour modifiers }` (keyword read), as an
    /// object so it can stand inside CSG.
    pub(super) fn parse_light_source(&mut self, kw: Tok) -> PResult<Object> {
        use Keyword as K;
        self.expect_open("light_source")?;
        let t = self.next()?;
        let light_ident = match t.kind {
            TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                Some(Value::Object(o)) if matches!(o.shape, Shape::Light(_)) => Some((**o).clone()),
                Some(Value::Object(_)) => return self.expected("'light source identifier or position'", t),
                _ => None,
            },
            _ => None,
        };
        let mut obj = match light_ident {
            Some(o) => o,
            None => {
                self.unget(t);
                let position = self.parse_vector()?;
                self.opt_comma()?;
                let colour = self.parse_rgb()?;
                Object::new(
                    Shape::Light(Box::new(LightSource::point(position, colour, kw.span))),
                    kw.span,
                )
            }
        };
        loop {
            let t = self.next()?;
            let Some(k) = t.keyword() else {
                if t.is(Punct::RBrace) {
                    break;
                }
                return self.no_matching("light_source", t);
            };
            if is_transform_keyword(k) {
                let (op, tr) = self.parse_transform_statement(t)?;
                obj.apply(op, &tr);
                continue;
            }
            let Shape::Light(light) = &mut obj.shape else {
                unreachable!("a light_source object holds a light")
            };
            let light: &mut LightSource = light;
            match k {
                K::Spotlight => {
                    light.kind = LightKind::Spot;
                    light.radius = 30f64.to_radians().cos();
                    light.falloff = 45f64.to_radians().cos();
                    light.tightness = 0.0;
                }
                K::Cylinder => {
                    light.kind = LightKind::Cylinder;
                    light.radius = 0.75;
                    light.falloff = 1.0;
                    light.tightness = 0.0;
                    light.parallel = true;
                }
                K::Parallel => light.parallel = true,
                K::Shadowless => light.kind = LightKind::Fill,
                K::PointAt => {
                    if matches!(light.kind, LightKind::Spot | LightKind::Cylinder) || light.parallel {
                        light.point_at = self.parse_vector()?;
                    } else {
                        return self.not_with(t, "standard light source");
                    }
                }
                K::Tightness | K::Radius | K::Falloff => {
                    let spot = match light.kind {
                        LightKind::Spot => true,
                        LightKind::Cylinder => false,
                        _ => return self.not_with(t, "standard light source"),
                    };
                    let v = self.parse_float()?;
                    match k {
                        K::Tightness => light.tightness = v,
                        K::Radius if spot => light.radius = v.to_radians().cos(),
                        K::Falloff if spot => light.falloff = v.to_radians().cos(),
                        K::Radius => light.radius = v,
                        _ => light.falloff = v,
                    }
                }
                K::AreaLight => {
                    // The commas are optional, as everywhere POV-Ray parses a comma.
                    let axis1 = self.parse_vector()?;
                    self.opt_comma()?;
                    let axis2 = self.parse_vector()?;
                    self.opt_comma()?;
                    let n1 = self.parse_float()? as i64;
                    self.opt_comma()?;
                    let n2 = self.parse_float()? as i64;
                    if n1 == 0 || n2 == 0 {
                        return self.err(t.span, "Area lights must have at least one point per axis.");
                    }
                    let (jitter, adaptive, circular, orient) =
                        light.area.as_ref().map_or((false, 100, false, false), |a| {
                            (a.jitter, a.adaptive, a.circular, a.orient)
                        });
                    light.area = Some(rovray_scene::AreaLight {
                        axis1,
                        axis2,
                        size1: n1.max(1) as u32,
                        size2: n2.max(1) as u32,
                        jitter,
                        adaptive,
                        circular,
                        orient,
                    });
                }
                K::Jitter => area_mut(light).jitter = true,
                K::Circular => area_mut(light).circular = true,
                K::Orient => area_mut(light).orient = true,
                K::Adaptive => {
                    let v = self.parse_float()?;
                    area_mut(light).adaptive = v.max(0.0) as u32;
                }
                K::AreaIllumination => {
                    let on = self.optional_bool()?;
                    light.area_illumination = on;
                }
                K::FadeDistance => {
                    let v = self.parse_float()?;
                    light.fade_distance = v;
                }
                K::FadePower => {
                    let v = self.parse_float()?;
                    light.fade_power = v;
                }
                K::ColorMap => {
                    let map = self.parse_colour_map()?;
                    light.colour = map.entries.iter().fold(Rgb::BLACK, |acc, (v, c)| acc + c.rgb() * *v);
                }
                K::LooksLike | K::ProjectedThrough => {
                    let (what, centre) = if k == K::LooksLike {
                        ("looks_like", Some(light.position))
                    } else {
                        ("projected_through", None)
                    };
                    let taken = if k == K::LooksLike {
                        light.looks_like.is_some()
                    } else {
                        light.projected_through.is_some()
                    };
                    if taken {
                        return self.err(t.span, format!("Only one {what} allowed per light source."));
                    }
                    let o = self.light_child(t, what, centre)?;
                    if k == K::LooksLike {
                        light.looks_like = Some(Box::new(o));
                    } else {
                        light.projected_through = Some(Box::new(o));
                    }
                }
                K::MediaInteraction => light.media_interaction = self.optional_bool()?,
                K::MediaAttenuation => light.media_attenuation = self.optional_bool()?,
                K::Photons => {
                    self.expect_open("photons")?;
                    self.skip_balanced()?;
                }
                _ => return self.no_matching("light_source", t),
            }
        }
        let Shape::Light(light) = &mut obj.shape else {
            unreachable!("a light_source object holds a light")
        };
        light.finish();
        if light.area.as_ref().is_some_and(|a| a.size1 == 0) {
            light.area = None;
        }
        if let Some(a) = &mut light.area {
            if a.circular && (a.size1 <= 1 || a.size2 <= 1) {
                return self.err(kw.span, "Circular area light must have more than 1 point per axis.");
            }
            if a.orient && !a.circular {
                a.circular = true;
            }
        }
        Ok(obj)
    }

    /// `{ object modifiers }` of `looks_like` (moved to the light's centre
    /// before its own modifiers) or `projected_through`.
    fn light_child(&mut self, t: Tok, what: &str, centre: Option<rovray_scene::glam::DVec3>) -> PResult<Object> {
        self.expect_open(what)?;
        let mut o = match self.object_ident_start()? {
            Some(o) => o,
            None => {
                let p = self.peek()?;
                match p.keyword() {
                    Some(k) if super::objects::is_object_keyword(k) => self.parse_object()?,
                    _ => return self.expected("'object'", p),
                }
            }
        };
        if let Some(c) = centre {
            o.apply(TransformOp::Translate(c), &Transform::translation(c));
        }
        let mut o = self.finish_object(o, t, what)?;
        if centre.is_some() {
            o.flags.no_shadow = true;
        } else {
            o.texture = None;
            o.interior = None;
        }
        Ok(o)
    }

    /// "Keyword 'k' cannot be used with …".
    fn not_with<T>(&mut self, t: Tok, with: &str) -> PResult<T> {
        let k = t.keyword().map_or("?", |k| k.as_str());
        self.err(t.span, format!("Keyword '{k}' cannot be used with {with}."))
    }
}

/// The area settings a flag keyword changes (created if `area_light` has
/// not been given yet: POV-Ray sets the flag anyway).
fn area_mut(light: &mut LightSource) -> &mut AreaLight {
    light.area.get_or_insert(AreaLight {
        axis1: rovray_scene::glam::DVec3::Z,
        axis2: rovray_scene::glam::DVec3::Y,
        size1: 0,
        size2: 0,
        jitter: false,
        adaptive: 100,
        circular: false,
        orient: false,
    })
}
