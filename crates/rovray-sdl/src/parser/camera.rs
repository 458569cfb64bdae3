//! `camera { }`: statements are collected, then applied in POV-Ray's fixed
//! order (angle, look_at, orthographic resize, transformations).

use super::stream::Tok;
use super::transform::is_transform_keyword;
use super::{PResult, Parser};
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::glam::DVec3;
use rovray_scene::{Camera, Projection, Transform};

/// Camera statements as written, before they are resolved.
struct CameraSpec {
    projection: Projection,
    location: DVec3,
    direction: DVec3,
    up: DVec3,
    right: DVec3,
    sky: DVec3,
    look_at: Option<DVec3>,
    angle: Option<f64>,
    v_angle: Option<f64>,
    up_given: bool,
    right_given: bool,
    transform: Option<Transform>,
    normal: Option<rovray_scene::Normal>,
    aperture: f64,
    blur_samples: (i64, i64),
    confidence: f64,
    variance: f64,
    focal_point: Option<DVec3>,
    mesh: Option<std::sync::Arc<rovray_scene::MeshCamera>>,
}

impl Default for CameraSpec {
    fn default() -> Self {
        let c = Camera::default();
        CameraSpec {
            projection: c.projection,
            location: c.location,
            direction: c.direction,
            up: c.up,
            right: c.right,
            sky: DVec3::Y,
            look_at: None,
            angle: None,
            v_angle: None,
            up_given: false,
            right_given: false,
            transform: None,
            normal: None,
            aperture: 0.0,
            blur_samples: (0, 0),
            confidence: 0.9,
            variance: 1.0 / 10000.0,
            focal_point: None,
            mesh: None,
        }
    }
}

impl Parser {
    /// `camera { … }` (keyword read).
    pub(super) fn parse_camera(&mut self, kw: Tok) -> PResult<Camera> {
        self.expect_open("camera")?;
        let t = self.next()?;
        if let TokenKind::Ident(sym) = t.kind {
            if let Some(Value::Camera(c)) = self.scopes.lookup(sym) {
                let mut cam = (**c).clone();
                loop {
                    let t = self.next()?;
                    if t.is(Punct::RBrace) {
                        return Ok(cam);
                    }
                    match t.keyword() {
                        Some(k) if is_transform_keyword(k) => {
                            let (_, tr) = self.parse_transform_statement(t)?;
                            transform_camera(&mut cam, &tr);
                        }
                        _ => return self.no_matching("camera", t),
                    }
                }
            }
        }
        self.unget(t);
        let mut s = CameraSpec::default();
        use Keyword::*;
        loop {
            let t = self.next()?;
            let Some(k) = t.keyword() else {
                if t.is(Punct::RBrace) {
                    break;
                }
                return self.no_matching("camera", t);
            };
            match k {
                Perspective => s.projection = Projection::Perspective,
                Orthographic => s.projection = Projection::Orthographic,
                Fisheye => s.projection = Projection::Fisheye,
                UltraWideAngle => s.projection = Projection::UltraWideAngle,
                Omnimax => s.projection = Projection::Omnimax,
                Panoramic => s.projection = Projection::Panoramic,
                Spherical => s.projection = Projection::Spherical,
                Cylinder => {
                    let n = self.parse_float()? as i64;
                    if !(1..=4).contains(&n) {
                        return self.err(t.span, "Invalid cylinder camera type, valid are types 1 to 4.");
                    }
                    s.projection = Projection::Cylinder(n as u8);
                }
                MeshCamera => {
                    s.projection = Projection::Mesh;
                    s.mesh = Some(std::sync::Arc::new(self.parse_mesh_camera(t)?));
                }
                Location => s.location = self.parse_vector()?,
                Direction => s.direction = self.parse_vector()?,
                Up => {
                    s.up = self.parse_vector()?;
                    s.up_given = true;
                }
                Right => {
                    s.right = self.parse_vector()?;
                    s.right_given = true;
                }
                Sky => s.sky = self.parse_vector()?,
                LookAt => s.look_at = Some(self.parse_vector()?),
                Angle => {
                    let a = self.parse_float()?;
                    if a < 0.0 {
                        return self.err(t.span, "Negative viewing angle.");
                    }
                    s.angle = Some(a);
                    if s.projection == Projection::Spherical {
                        // `angle H [,] [V]`: V defaults to half of H.
                        self.opt_comma()?;
                        let next = self.peek()?;
                        s.v_angle = Some(if self.starts_expression(next) {
                            self.parse_float()?
                        } else {
                            a / 2.0
                        });
                    }
                }
                Aperture => s.aperture = self.parse_float()?,
                FocalPoint => s.focal_point = Some(self.parse_vector()?),
                BlurSamples => {
                    let a = self.parse_float()?;
                    s.blur_samples = if self.accept(Punct::Comma)? {
                        let b = self.parse_float()? as i64;
                        let m = a as i64;
                        if m <= 0 {
                            return self.err(t.span, "Illegal minimum number of focal blur samples.");
                        }
                        if m > b {
                            return self.err(t.span, "Focal blur samples minimum exceeds maximum.");
                        }
                        (m, b)
                    } else {
                        (0, a as i64)
                    };
                }
                Confidence => {
                    let c = self.parse_float()?;
                    if c > 0.0 && c < 1.0 {
                        s.confidence = c;
                    } else {
                        self.warn(t.span, "Illegal confidence value. Using default 0.9.");
                        s.confidence = 0.9;
                    }
                }
                Variance => {
                    let v = self.parse_float()?;
                    if (0.0..=1.0).contains(&v) {
                        s.variance = v;
                    } else {
                        self.warn(t.span, "Illegal variance value. Using default 0.0001.");
                        s.variance = 1.0 / 10000.0;
                    }
                }
                Normal => {
                    self.expect_open("normal")?;
                    let base = s.normal.take();
                    s.normal = Some(self.parse_normal_body(base)?);
                }
                _ if is_transform_keyword(k) => {
                    let (_, tr) = self.parse_transform_statement(t)?;
                    s.transform = Some(match s.transform {
                        Some(old) => old.then(&tr),
                        None => tr,
                    });
                }
                _ => return self.no_matching("camera", t),
            }
        }
        self.resolve_camera(s, kw)
    }

    fn resolve_camera(&mut self, s: CameraSpec, kw: Tok) -> PResult<Camera> {
        let defaults = Camera::default();
        let spherical = s.projection == Projection::Spherical;
        let mut cam = Camera {
            projection: s.projection,
            location: s.location,
            direction: s.direction,
            up: s.up,
            right: s.right,
            angle: s.angle.unwrap_or(if spherical { 360.0 } else { defaults.angle }),
            v_angle: s.v_angle.unwrap_or(defaults.v_angle),
            normal: s.normal,
            focal_blur: None,
            mesh: s.mesh,
        };
        let planar = matches!(s.projection, Projection::Perspective | Projection::Orthographic);
        // POV-Ray's focal distance without focal_point: 1 unless an angle
        // or look_at fixed the direction's length.
        let mut direction_length = 1.0;
        if let Some(a) = s.angle.filter(|_| planar) {
            if a >= 180.0 {
                return self.err(kw.span, "Viewing angle has to be smaller than 180 degrees.");
            }
            if a > 0.0 {
                let len = cam.right.length() / (2.0 * (a.to_radians() / 2.0).tan());
                cam.direction = cam.direction.normalize() * len;
                direction_length = len;
            }
        }
        if let Some(look_at) = s.look_at {
            let (dl, ul, rl) = (cam.direction.length(), cam.up.length(), cam.right.length());
            let handed = cam.up.cross(cam.direction).dot(cam.right);
            let to = look_at - cam.location;
            if to.length_squared() < 1e-10 {
                return self.err(kw.span, "Camera location and look_at point must be different.");
            }
            let d = to.normalize();
            let mut r = s.sky.cross(d);
            if r.x.abs() < 1e-10 && r.y.abs() < 1e-10 && r.z.abs() < 1e-10 {
                self.warn(
                    kw.span,
                    "Camera look_at is parallel to sky; keeping the old right vector.",
                );
                r = cam.right;
            }
            let r = r.normalize();
            let u = d.cross(r);
            cam.direction = d * dl;
            direction_length = dl;
            cam.right = if handed > 0.0 { r * rl } else { r * -rl };
            cam.up = u * ul;
        }
        if cam.projection == Projection::Orthographic && ((!s.up_given && !s.right_given) || s.angle.is_some()) {
            let k1 = (s.look_at.unwrap_or(DVec3::Z) - s.location).length();
            let k2 = cam.direction.length();
            if k1 > 1e-10 && k2 > 1e-10 {
                cam.right *= k1 / k2;
                cam.up *= k1 / k2;
            }
        }
        if s.aperture != 0.0 && s.blur_samples.1 > 0 {
            let mut focal_distance = match s.focal_point {
                Some(p) => (p - s.location).length(),
                None => direction_length,
            };
            if focal_distance == 0.0 {
                focal_distance = 1.0;
            }
            cam.focal_blur = Some(rovray_scene::FocalBlur {
                aperture: s.aperture,
                min_samples: s.blur_samples.0 as usize,
                max_samples: s.blur_samples.1 as usize,
                confidence: s.confidence,
                variance: s.variance,
                focal_distance,
            });
        }
        if let Some(t) = s.transform {
            transform_camera(&mut cam, &t);
        }
        Ok(cam)
    }
}

fn transform_camera(cam: &mut Camera, t: &Transform) {
    cam.location = t.point(cam.location);
    cam.direction = t.direction(cam.direction);
    cam.up = t.direction(cam.up);
    cam.right = t.direction(cam.right);
}
