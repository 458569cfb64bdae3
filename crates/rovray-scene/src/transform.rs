//! Affine transformations with their inverses, composed the way POV-Ray
//! composes SDL transformation statements (each one applied after the
//! previous ones).
//!
//! POV-Ray multiplies row vectors by its matrices; here the matrices are kept
//! in glam's column-vector form (the transpose), so `matrix * p` maps a local
//! point to the world.

use glam::{DMat4, DVec3, DVec4};

/// A transformation and its inverse.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transform {
    /// Local → world.
    pub matrix: DMat4,
    /// World → local.
    pub inverse: DMat4,
}

impl Default for Transform {
    fn default() -> Self {
        Transform::IDENTITY
    }
}

impl Transform {
    /// The identity.
    pub const IDENTITY: Transform = Transform {
        matrix: DMat4::IDENTITY,
        inverse: DMat4::IDENTITY,
    };

    /// `translate v`.
    pub fn translation(v: DVec3) -> Self {
        Transform {
            matrix: DMat4::from_translation(v),
            inverse: DMat4::from_translation(-v),
        }
    }

    /// `scale v` (components already made non-zero by the caller).
    pub fn scaling(v: DVec3) -> Self {
        Transform {
            matrix: DMat4::from_scale(v),
            inverse: DMat4::from_scale(DVec3::new(1.0 / v.x, 1.0 / v.y, 1.0 / v.z)),
        }
    }

    /// `rotate <a,b,c>` in degrees: about x by a, then y by b, then z by c.
    pub fn rotation(degrees: DVec3) -> Self {
        let r = degrees * (std::f64::consts::PI / 180.0);
        let (sx, cx) = r.x.sin_cos();
        let (sy, cy) = r.y.sin_cos();
        let (sz, cz) = r.z.sin_cos();
        // Column-vector matrices of the three single-axis rotations.
        let mx = DMat4::from_cols(
            DVec4::new(1.0, 0.0, 0.0, 0.0),
            DVec4::new(0.0, cx, sx, 0.0),
            DVec4::new(0.0, -sx, cx, 0.0),
            DVec4::W,
        );
        let my = DMat4::from_cols(
            DVec4::new(cy, 0.0, -sy, 0.0),
            DVec4::Y,
            DVec4::new(sy, 0.0, cy, 0.0),
            DVec4::W,
        );
        let mz = DMat4::from_cols(
            DVec4::new(cz, sz, 0.0, 0.0),
            DVec4::new(-sz, cz, 0.0, 0.0),
            DVec4::Z,
            DVec4::W,
        );
        let matrix = mz * my * mx;
        Transform {
            matrix,
            inverse: matrix.transpose(),
        }
    }

    /// Rotation about `axis` (any length) by `degrees`, as `vaxis_rotate`.
    pub fn axis_rotation(axis: DVec3, degrees: f64) -> Self {
        Self::axis_rotation_radians(axis, degrees.to_radians())
    }

    /// Rotation about `axis` (any length) by `radians`.
    pub fn axis_rotation_radians(axis: DVec3, radians: f64) -> Self {
        let len = axis.length();
        let a = if len > 0.0 { axis * (1.0 / len) } else { DVec3::ZERO };
        let (s, c) = radians.sin_cos();
        let (x, y, z) = (a.x, a.y, a.z);
        let cc = 1.0 - c;
        // Rows of POV-Ray's row-vector matrix become columns here.
        let matrix = DMat4::from_cols(
            DVec4::new(x * x + c * (1.0 - x * x), x * y * cc + z * s, x * z * cc - y * s, 0.0),
            DVec4::new(x * y * cc - z * s, y * y + c * (1.0 - y * y), y * z * cc + x * s, 0.0),
            DVec4::new(x * z * cc + y * s, y * z * cc - x * s, z * z + c * (1.0 - z * z), 0.0),
            DVec4::W,
        );
        Transform {
            matrix,
            inverse: matrix.transpose(),
        }
    }

    /// `matrix <m00,m01,m02, m10,…, m32>` in POV-Ray's row order. Returns
    /// `None` when the matrix cannot be inverted.
    pub fn from_pov_matrix(m: [f64; 12]) -> Option<Self> {
        let matrix = DMat4::from_cols(
            DVec4::new(m[0], m[1], m[2], 0.0),
            DVec4::new(m[3], m[4], m[5], 0.0),
            DVec4::new(m[6], m[7], m[8], 0.0),
            DVec4::new(m[9], m[10], m[11], 1.0),
        );
        let det = matrix.determinant();
        if det.abs() < 1e-300 || !det.is_finite() {
            return None;
        }
        Some(Transform {
            matrix,
            inverse: matrix.inverse(),
        })
    }

    /// `self` followed by `next`.
    pub fn then(&self, next: &Transform) -> Transform {
        Transform {
            matrix: next.matrix * self.matrix,
            inverse: self.inverse * next.inverse,
        }
    }

    /// The inverse transformation.
    pub fn inverted(&self) -> Transform {
        Transform {
            matrix: self.inverse,
            inverse: self.matrix,
        }
    }

    /// POV-Ray's `Compute_Coordinate_Transform`: local z = 0..1 along the unit
    /// vector `up` from `origin`, local x and y scaled by `radius` (cylinders,
    /// cones, discs).
    pub fn coordinate_frame(origin: DVec3, up: DVec3, radius: f64, length: f64) -> Self {
        let scale = Transform::scaling(DVec3::new(radius, radius, length));
        let mut up = up;
        let axis = if up.z.abs() > 1.0 - 1e-10 {
            up.z = if up.z > 0.0 { 1.0 } else { -1.0 };
            DVec3::X
        } else {
            DVec3::new(-up.y, up.x, 0.0)
        };
        let rotation = Transform::axis_rotation_radians(axis, up.z.acos());
        scale.then(&rotation).then(&Transform::translation(origin))
    }

    /// The frame of a plane figure (polygons): world → local maps `p` to
    /// `((p − o)·u, (p − o)·v, (p − o)·w)` for orthonormal `u`, `v`, `w`.
    pub fn from_frame(o: DVec3, u: DVec3, v: DVec3, w: DVec3) -> Self {
        let inverse = DMat4::from_cols(
            DVec4::new(u.x, v.x, w.x, 0.0),
            DVec4::new(u.y, v.y, w.y, 0.0),
            DVec4::new(u.z, v.z, w.z, 0.0),
            DVec4::new(-o.dot(u), -o.dot(v), -o.dot(w), 1.0),
        );
        Transform {
            matrix: inverse.inverse(),
            inverse,
        }
    }

    /// Maps a point local → world.
    #[inline]
    pub fn point(&self, p: DVec3) -> DVec3 {
        self.matrix.transform_point3(p)
    }

    /// Maps a direction local → world.
    #[inline]
    pub fn direction(&self, d: DVec3) -> DVec3 {
        self.matrix.transform_vector3(d)
    }

    /// Maps a surface normal local → world (inverse transpose), unnormalised.
    #[inline]
    pub fn normal(&self, n: DVec3) -> DVec3 {
        let m = &self.inverse;
        DVec3::new(
            n.x * m.x_axis.x + n.y * m.x_axis.y + n.z * m.x_axis.z,
            n.x * m.y_axis.x + n.y * m.y_axis.y + n.z * m.y_axis.z,
            n.x * m.z_axis.x + n.y * m.z_axis.y + n.z * m.z_axis.z,
        )
    }

    /// Maps a point world → local.
    #[inline]
    pub fn inverse_point(&self, p: DVec3) -> DVec3 {
        self.inverse.transform_point3(p)
    }

    /// Maps a direction world → local.
    #[inline]
    pub fn inverse_direction(&self, d: DVec3) -> DVec3 {
        self.inverse.transform_vector3(d)
    }

    /// Maps a normal world → local (transpose of the forward matrix).
    #[inline]
    pub fn inverse_normal(&self, n: DVec3) -> DVec3 {
        let m = &self.matrix;
        DVec3::new(
            n.x * m.x_axis.x + n.y * m.x_axis.y + n.z * m.x_axis.z,
            n.x * m.y_axis.x + n.y * m.y_axis.y + n.z * m.y_axis.z,
            n.x * m.z_axis.x + n.y * m.z_axis.y + n.z * m.z_axis.z,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn rotations_follow_povray_conventions() {
        // Verified mappings from the rendering reference.
        let r = Transform::rotation(DVec3::new(0.0, 0.0, 90.0));
        assert!(close(r.point(DVec3::X), DVec3::Y));
        let r = Transform::rotation(DVec3::new(0.0, 90.0, 0.0));
        assert!(close(r.point(DVec3::X), -DVec3::Z));
        assert!(close(r.point(-DVec3::Z), -DVec3::X));
        let r = Transform::rotation(DVec3::new(90.0, 0.0, 0.0));
        assert!(close(r.point(-DVec3::Z), DVec3::Y));
        let r = Transform::rotation(DVec3::new(90.0, 90.0, 0.0));
        assert!(close(r.point(DVec3::X), -DVec3::Z));
        assert!(close(r.point(-DVec3::Z), DVec3::Y));
    }

    #[test]
    fn axis_rotation_matches_vaxis_rotate() {
        let r = Transform::axis_rotation(DVec3::Z, 90.0);
        assert!(close(r.point(DVec3::X), DVec3::Y));
    }

    #[test]
    fn pov_matrix_rows_are_read_in_order() {
        let t = Transform::from_pov_matrix([0., 1., 0., -1., 0., 0., 0., 0., 1., 0., 0.5, 0.]).unwrap();
        assert!(close(t.point(DVec3::X), DVec3::new(0.0, 1.5, 0.0)));
    }

    #[test]
    fn composition_applies_first_then_next() {
        let t = Transform::translation(DVec3::X).then(&Transform::scaling(DVec3::splat(2.0)));
        assert!(close(t.point(DVec3::ZERO), DVec3::new(2.0, 0.0, 0.0)));
        assert!(close(t.inverse_point(DVec3::new(2.0, 0.0, 0.0)), DVec3::ZERO));
    }

    #[test]
    fn normals_use_the_inverse_transpose() {
        let t = Transform::scaling(DVec3::new(2.0, 1.0, 1.0));
        let n = t.normal(DVec3::new(1.0, 1.0, 0.0));
        assert!(close(n, DVec3::new(0.5, 1.0, 0.0)));
    }
}
