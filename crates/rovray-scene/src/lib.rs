//! rovray's scene IR: plain data describing a scene to render, produced by the
//! SDL front end (`rovray-sdl`) and consumed by the renderer (`rovray-render`).
//!
//! Geometry is `f64` (glam's `DVec3`/`DMat4`), as POV-Ray computes it; colours
//! are `f32`, as POV-Ray stores them. There is no syntax and no rendering here.

mod atmosphere;
mod camera;
mod colour;
mod function;
mod glyph;
mod hash;
mod image;
mod isosurface;
mod light;
mod media;
mod mesh;
mod object;
mod patch;
mod pattern;
mod scene;
mod services;
mod settings;
mod span;
mod spline;
mod texture;
mod transform;
mod version;

pub use atmosphere::{Fog, FogKind, Rainbow, SkySphere};
pub use camera::{Camera, FocalBlur, MeshCamera, Projection};
pub use colour::{Rgb, Rgbft, GREY_WEIGHTS};
pub use function::{Expr, Function, FunctionBody, Member, Op1, Op2};
pub use glyph::{Glyph, GlyphSegment};
pub use hash::{CheapHasher, CheapMap};
pub use image::{HeightField, ImageData, ImageMap, MapType};
pub use isosurface::{IsoContainer, Isosurface, Parametric};
pub use light::{AreaLight, LightKind, LightSource};
pub use media::Media;
pub use mesh::{
    dominant_axis, mesh_triangle_frame, projection_axes, smooth_frame, MeshData, MeshTriangle, TriangleCorners,
    TriangleFrame,
};
pub use object::{
    BlobComponent, BlobKind, Csg, CsgOp, Object, ObjectFlags, Shape, SplineKind, SweepSpline, TransformOp,
};
pub use patch::{BicubicPatch, JuliaAlgebra, JuliaFractal, JuliaFunction};
pub use pattern::{
    BlackHole, BlendMap, Crackle, DensityGrid, Facets, Fractal, FractalKind, MappingWarp, ObjectPattern, Pattern,
    PatternKind, Slope, Turbulence, Warp, Wave,
};
pub use scene::Scene;
pub use services::RenderServices;
pub use settings::GlobalSettings;
pub use span::{FileId, Span};
pub use spline::{Spline, SplineEntry, SplineInterpolation};
pub use texture::{Finish, Interior, Irid, Layer, Normal, NormalMap, Pigment, Texture, TextureMap};
pub use transform::Transform;
pub use version::{Behaviour, LanguageVersion, IMPLICIT_EFFECTIVE_VERSION};

pub use glam;
