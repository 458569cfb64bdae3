//! Triangle meshes (`mesh`, `mesh2`) as POV-Ray stores them after parsing:
//! vertices and normals in single precision, each triangle with its
//! precomputed plane, dominant axis and smooth-normal interpolation data.
//! The precomputation lives here because it happens at parse time on the
//! parsed (double) points, before the mesh's transformations.

use crate::Texture;
use glam::{DVec3, Vec3};
use std::sync::Arc;

/// One triangle of a mesh.
///
/// What every triangle needs to be hit (24 bytes, so that big meshes stay
/// small); what only some need is in [`TriangleCorners`].
#[derive(Clone, Debug, PartialEq)]
pub struct MeshTriangle {
    /// Vertex indices (after POV-Ray's orientation swap).
    pub p: [u32; 3],
    /// Index of the face normal in the normal list.
    pub normal: u32,
    /// Plane constant: `normal·p + distance = 0`.
    pub distance: f32,
    /// Axis dropped for the inside test (0, 1, 2).
    pub dominant_axis: u8,
    /// Axis used for the smooth-normal parameter.
    pub v_axis: u8,
    /// The triangle interpolates vertex normals.
    pub smooth: bool,
    /// The triangle blends three textures.
    pub three_textures: bool,
}

/// The per-corner data of a triangle that plain meshes do without.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TriangleCorners {
    /// Vertex normal indices (smooth triangles).
    pub n: [u32; 3],
    /// Direction measuring the way from vertex 1 to the opposite edge
    /// (smooth triangles).
    pub perp: Vec3,
    /// uv indices.
    pub uv: [u32; 3],
    /// Texture indices into [`MeshData::textures`] (−1: none); all three
    /// are used with `texture_list`.
    pub textures: [i32; 3],
}

impl Default for TriangleCorners {
    fn default() -> Self {
        TriangleCorners {
            n: [0; 3],
            perp: Vec3::ZERO,
            uv: [0; 3],
            textures: [-1; 3],
        }
    }
}

/// The shared data of a mesh.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct MeshData {
    /// Vertices.
    pub vertices: Vec<Vec3>,
    /// Face and vertex normals.
    pub normals: Vec<Vec3>,
    /// uv coordinates.
    pub uvs: Vec<[f64; 2]>,
    /// Textures of single triangles.
    pub textures: Vec<Arc<Texture>>,
    /// The triangles.
    pub triangles: Vec<MeshTriangle>,
    /// Per triangle, once any triangle is smooth: vertex normal indices
    /// and the interpolation direction (filled by [`MeshData::push_triangle`]).
    pub smooth_corners: Vec<([u32; 3], Vec3)>,
    /// Per triangle, once any triangle has uv indices other than 0.
    pub uv_indices: Vec<[u32; 3]>,
    /// Per triangle, once any triangle has a texture.
    pub texture_indices: Vec<[i32; 3]>,
    /// Unit direction for inside tests (meshes are solid only with one).
    pub inside_vector: Option<DVec3>,
}

impl MeshData {
    /// Adds a triangle; the per-corner lists grow only once a triangle
    /// needs them (earlier triangles get the defaults there).
    pub fn push_triangle(&mut self, tri: MeshTriangle, corners: TriangleCorners) {
        let index = self.triangles.len();
        let d = TriangleCorners::default();
        if !self.smooth_corners.is_empty() || corners.n != d.n || corners.perp != d.perp {
            self.smooth_corners.resize(index, (d.n, d.perp));
            self.smooth_corners.push((corners.n, corners.perp));
        }
        if !self.uv_indices.is_empty() || corners.uv != d.uv {
            self.uv_indices.resize(index, d.uv);
            self.uv_indices.push(corners.uv);
        }
        if !self.texture_indices.is_empty() || corners.textures != d.textures {
            self.texture_indices.resize(index, d.textures);
            self.texture_indices.push(corners.textures);
        }
        self.triangles.push(tri);
    }

    /// Vertex normal indices and interpolation direction of triangle `i`.
    pub fn smooth_corners(&self, i: usize) -> ([u32; 3], Vec3) {
        self.smooth_corners.get(i).copied().unwrap_or(([0; 3], Vec3::ZERO))
    }

    /// uv indices of triangle `i`.
    pub fn uv_indices(&self, i: usize) -> [u32; 3] {
        self.uv_indices.get(i).copied().unwrap_or([0; 3])
    }

    /// Texture indices of triangle `i` (−1: none).
    pub fn texture_indices(&self, i: usize) -> [i32; 3] {
        self.texture_indices.get(i).copied().unwrap_or([-1; 3])
    }
}

/// Index of the largest absolute component; ties go to the later axis.
pub fn dominant_axis(n: DVec3) -> u8 {
    let (ax, ay, az) = (n.x.abs(), n.y.abs(), n.z.abs());
    if ax > ay {
        if ax > az {
            0
        } else {
            2
        }
    } else if ay > az {
        1
    } else {
        2
    }
}

/// The two axes kept when `axis` is dropped.
pub fn projection_axes(axis: u8) -> (usize, usize) {
    match axis {
        0 => (1, 2),
        1 => (0, 2),
        _ => (0, 1),
    }
}

/// Normalises by multiplying with the reciprocal length, as POV-Ray does.
fn normalise(v: DVec3) -> DVec3 {
    v * (1.0 / v.length())
}

/// What `Compute_Mesh_Triangle` derives from three points.
pub struct TriangleFrame {
    /// Unit face normal.
    pub normal: DVec3,
    /// Plane constant.
    pub distance: f64,
    /// Dominant axis.
    pub dominant_axis: u8,
    /// Whether vertices 1 and 2 must be swapped.
    pub swap: bool,
    /// Smooth-normal axis.
    pub v_axis: u8,
    /// Smooth-normal direction (zero unless asked for: only smooth
    /// triangles use it).
    pub perp: DVec3,
}

/// POV-Ray's per-triangle precomputation of meshes; None when the
/// triangle is degenerate (zero area). The smooth-normal direction is
/// computed only for a `smooth` triangle.
pub fn mesh_triangle_frame(p1: DVec3, p2: DVec3, p3: DVec3, smooth: bool) -> Option<TriangleFrame> {
    let n = (p3 - p1).cross(p2 - p1);
    let len = n.length();
    if len == 0.0 {
        return None;
    }
    let normal = n * (1.0 / len);
    let distance = -normal.dot(p1);
    let axis = dominant_axis(normal);
    let (u, v) = projection_axes(axis);
    let swap = (p2[u] - p3[u]) * (p2[v] - p1[v]) < (p2[v] - p3[v]) * (p2[u] - p1[u]);
    let (p1, p2) = if swap { (p2, p1) } else { (p1, p2) };
    let (v_axis, perp) = if smooth {
        smooth_frame(p1, p2, p3)
    } else {
        (dominant_axis(p3 - p2), DVec3::ZERO)
    };
    Some(TriangleFrame {
        normal,
        distance,
        dominant_axis: axis,
        swap,
        v_axis,
        perp,
    })
}

/// The smooth-normal interpolation frame: the axis along which the point
/// on edge 2→3 is parametrised, and the vector whose dot product with
/// `x − p1` is 0 at `p1` and 1 on the opposite edge.
pub fn smooth_frame(p1: DVec3, p2: DVec3, p3: DVec3) -> (u8, DVec3) {
    let v_axis = dominant_axis(p3 - p2);
    let a = normalise(p2 - p3);
    let b = p1 - p3;
    let proj = b.dot(a);
    let perp = normalise(a * proj - b);
    let den = b.dot(perp);
    (v_axis, perp * (1.0 / -den))
}
