//! `mesh_camera { rays_per_pixel distribution [max_ray_distance] mesh … }`.

use super::stream::Tok;
use super::{PResult, Parser};
use crate::diagnostic::Diagnostic;
use crate::keywords::Keyword;
use crate::lexer::{Punct, TokenKind};
use crate::value::Value;
use rovray_scene::{MeshCamera, Object, Shape};

impl Parser {
    /// The block after `mesh_camera` (keyword read).
    pub(super) fn parse_mesh_camera(&mut self, kw: Tok) -> PResult<MeshCamera> {
        self.expect_open("mesh_camera")?;
        // POV-Ray takes no commas between these numbers.
        let rays = self.parse_float()?;
        let distribution = self.parse_float()?;
        let next = self.peek()?;
        if self.starts_expression(next) {
            let at = next.span;
            if self.parse_float()? != 0.0 {
                return Err(self.diag(Diagnostic::unsupported(at, "mesh_camera max_ray_distance")));
            }
        }
        let mut meshes = Vec::new();
        loop {
            let t = self.next()?;
            let object = match t.kind {
                TokenKind::Keyword(Keyword::Mesh) => self.parse_mesh(t)?,
                TokenKind::Keyword(Keyword::Mesh2) => self.parse_mesh2(t)?,
                TokenKind::Ident(sym) => match self.scopes.lookup(sym) {
                    Some(Value::Object(o)) => (**o).clone(),
                    _ => return self.expected("'mesh or mesh2'", t),
                },
                TokenKind::Keyword(Keyword::Smooth) => {
                    return Err(self.diag(Diagnostic::unsupported(t.span, "mesh_camera smooth")));
                }
                TokenKind::Punct(Punct::RBrace) => break,
                _ => return self.expected("'mesh or mesh2'", t),
            };
            let Object {
                shape: Shape::Mesh(data),
                transform,
                ..
            } = object
            else {
                return self.err(t.span, "mesh_camera objects must be meshes.");
            };
            meshes.push((data, transform.map(|t| *t)));
        }
        if meshes.is_empty() {
            return self.err(kw.span, "mesh_camera requires at least one mesh to be specified.");
        }
        if !(0.0..=3.0).contains(&distribution) {
            return self.err(kw.span, "Unrecognized distribution method.");
        }
        let distribution = distribution as u8;
        let rays_per_pixel = rays.max(0.0) as usize;
        if rays_per_pixel == 0 {
            return self.err(kw.span, "mesh_camera rays per pixel must be at least 1.");
        }
        if distribution == 0 && rays_per_pixel > meshes.len() {
            return self.err(
                kw.span,
                "mesh_camera distribution method 0 needs at least as many meshes as rays per pixel.",
            );
        }
        if matches!(distribution, 2 | 3) && rays_per_pixel != 1 {
            return self.err(
                kw.span,
                "mesh_camera distribution methods 2 and 3 take exactly one ray per pixel.",
            );
        }
        Ok(MeshCamera {
            rays_per_pixel,
            distribution,
            meshes,
        })
    }
}
