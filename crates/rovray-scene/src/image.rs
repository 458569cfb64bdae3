//! Bitmaps sampled by `image_map` pigments, `bump_map` normals and
//! `image_pattern`, and the grids of `height_field` shapes: the front end
//! decodes the files at parse time into these, so the renderer never reads
//! a file.

use crate::Rgbft;
use std::sync::Arc;

/// An image's pixels as float colours in the scene's working gamma, row 0
/// at the top of the file.
#[derive(Clone, Debug, PartialEq)]
pub struct ImageData {
    /// Width in pixels.
    pub width: usize,
    /// Height in pixels.
    pub height: usize,
    /// One colour per pixel, row by row (transmit = 1 − alpha).
    pub colours: Vec<Rgbft>,
    /// Palette images keep their indices (`use_index`).
    pub indices: Option<Vec<u8>>,
    /// Whether the file had an alpha channel or transparent palette entries.
    pub has_alpha: bool,
}

impl ImageData {
    /// Whether any pixel has filter or transmit.
    pub fn may_be_transparent(&self) -> bool {
        self.colours.iter().any(|c| !c.is_opaque())
    }
}

/// How an image is wrapped onto space: `map_type`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum MapType {
    /// 0: the unit square of the xy plane.
    #[default]
    Planar,
    /// 1: around a unit sphere.
    Spherical,
    /// 2: around a unit cylinder along y.
    Cylindrical,
    /// 5: around a torus of major radius 1.
    Torus,
}

/// An image with the settings of its `image_map { }` (or `bump_map`,
/// `image_pattern`) block.
#[derive(Clone, Debug, PartialEq)]
pub struct ImageMap {
    /// The pixels.
    pub image: Arc<ImageData>,
    /// `map_type`.
    pub map_type: MapType,
    /// `interpolate` 0 (none), 2 (bilinear), 3 (bicubic) or 4 (normalised distance).
    pub interpolate: u8,
    /// `once`: no tiling; outside the unit square is clear.
    pub once: bool,
    /// `repeat <u, v>`: tiles per unit.
    pub repeat: [f64; 2],
    /// `offset <u, v>`: shift in image widths and heights.
    pub offset: [f64; 2],
    /// `use_index`: palette indices rather than colours (bump maps).
    pub use_index: bool,
    /// `use_alpha`: image_pattern takes the transparency.
    pub use_alpha: bool,
    /// `premultiplied`: colours were stored multiplied by alpha.
    pub premultiplied: bool,
}

impl ImageMap {
    /// A map with POV-Ray's defaults.
    pub fn new(image: Arc<ImageData>) -> Self {
        ImageMap {
            image,
            map_type: MapType::Planar,
            interpolate: 0,
            once: false,
            repeat: [1.0, 1.0],
            offset: [0.0, 0.0],
            use_index: false,
            use_alpha: false,
            premultiplied: false,
        }
    }
}

/// A `height_field`'s grid of 16-bit heights. Its local space has x and z in
/// grid cells and y in height units (0 to 65536); the unit cube holds it
/// after the scaling the shape carries.
#[derive(Clone, Debug, PartialEq)]
pub struct HeightField {
    /// Grid points along x (image columns).
    pub columns: usize,
    /// Grid points along z (image rows, bottom row at z = 0).
    pub rows: usize,
    /// Heights, `rows` rows of `columns` values, row z = 0 first.
    pub heights: Arc<Vec<u16>>,
    /// `water_level` as a fraction of the full height.
    pub water_level: f64,
    /// `smooth`: normals interpolated between grid points.
    pub smooth: bool,
    /// `hierarchy` (on by default): traversal in blocks.
    pub hierarchy: bool,
}

impl HeightField {
    /// The height at grid point (x, z).
    pub fn at(&self, x: usize, z: usize) -> f64 {
        self.heights[z * self.columns + x] as f64
    }
}
