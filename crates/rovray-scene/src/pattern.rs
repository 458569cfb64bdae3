//! Patterns: functions from a point in pattern space to a value, shared by
//! pigments, normals and texture maps, with their warps and wave shaping.

use crate::Transform;
use glam::DVec3;

/// Turbulence parameters (classic `turbulence` or `warp { turbulence }`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Turbulence {
    /// Displacement amount per axis.
    pub amount: DVec3,
    /// Number of noise octaves (1..=10).
    pub octaves: u32,
    /// Amplitude factor per octave.
    pub omega: f64,
    /// Frequency factor per octave.
    pub lambda: f64,
}

impl Default for Turbulence {
    fn default() -> Self {
        Turbulence {
            amount: DVec3::ZERO,
            octaves: 6,
            omega: 0.5,
            lambda: 2.0,
        }
    }
}

/// Crackle settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crackle {
    /// Weights of the three nearest distances.
    pub form: DVec3,
    /// Distance metric exponent.
    pub metric: f64,
    /// Distance offset.
    pub offset: f64,
    /// `solid`: one noise value per cell.
    pub solid: bool,
}

impl Default for Crackle {
    fn default() -> Self {
        Crackle {
            form: DVec3::new(-1.0, 1.0, 0.0),
            metric: 2.0,
            offset: 0.0,
            solid: false,
        }
    }
}

/// The pattern functions rovray evaluates.
#[derive(Clone, Debug, PartialEq)]
pub enum PatternKind {
    /// No pattern (a `normal { }` with only modifiers): value 0, no perturbation.
    Plain,
    /// `average`: the map's entries mixed by their weights (value 0 itself).
    Average,
    /// `material_map`: the texture entry numbered by the image's palette
    /// index at the point (modulo the entry count).
    MaterialMap(std::sync::Arc<crate::ImageMap>),
    /// `uv_mapping`: the map's one entry is evaluated at the surface's
    /// `<u, v, 0>`; the wrapper's own transformations are ignored.
    UvMapping,
    /// `checker`: alternates 0 and 1 on unit cubes.
    Checker,
    /// `hexagon`: 0, 1, 2 on a hexagonal tiling of the xz plane.
    Hexagon,
    /// `square`: 0 to 3 on unit squares of the xz plane, four colours so no
    /// two neighbours match.
    Square,
    /// `triangular`: 0 to 5 on equilateral triangles of the xz plane.
    Triangular,
    /// `cubic`: 0 to 5 on the six pyramids around the axes (+x, +y, +z, −x,
    /// −y, −z).
    Cubic,
    /// `tiling n`: one of the 27 tilings of the xz plane, its value rising
    /// from each tile kind's centre to its edge.
    Tiling(i32),
    /// `brick`: 0 for mortar, 1 for brick.
    Brick {
        /// Brick size.
        size: DVec3,
        /// Mortar width.
        mortar: f64,
    },
    /// `gradient <v>`: distance along the (normalised) vector.
    Gradient(DVec3),
    /// `radial`: angle around the y axis.
    Radial,
    /// `onion`: concentric spheres.
    Onion,
    /// `leopard`: regular spots.
    Leopard,
    /// `spherical`: 1 at the origin down to 0 at radius 1.
    Spherical,
    /// `boxed`: like spherical with the max norm.
    Boxed,
    /// `cylindrical`: around the y axis.
    Cylindrical,
    /// `planar`: around the xz plane.
    Planar,
    /// `bozo`: noise (with its own default colour map).
    Bozo,
    /// `spotted`: the same noise, grey by default.
    Spotted,
    /// `bumps` used as a pigment: noise.
    Bumps,
    /// `dents` used as a pigment: noise cubed.
    Dents,
    /// `wrinkles` used as a pigment.
    Wrinkles,
    /// `granite`.
    Granite,
    /// `marble`: turbulent stripes along x.
    Marble,
    /// `wood`: turbulent rings around z.
    Wood,
    /// `agate` with its `agate_turb`.
    Agate(f64),
    /// `crackle`.
    Crackle(Crackle),
    /// `cells`: one random value per unit cube.
    Cells,
    /// `ripples`.
    Ripples,
    /// `waves`.
    Waves,
    /// `quilted` with `control0`, `control1`.
    Quilted(f64, f64),
    /// `function { … }`: the function's value at the point.
    Function(std::sync::Arc<crate::Function>),
    /// `pigment_pattern { … }`: the grey value of a pigment.
    PigmentPattern(Box<crate::Pigment>),
    /// `image_map` (the colours of an `image_map` pigment).
    ImageMap(std::sync::Arc<crate::ImageMap>),
    /// `image_pattern`: the grey (or alpha) of an image.
    ImagePattern(std::sync::Arc<crate::ImageMap>),
    /// `bump_map`: heights from an image (normals only).
    BumpMap(std::sync::Arc<crate::ImageMap>),
    /// `mandel`, `julia`, `magnet`.
    Fractal(Box<Fractal>),
    /// `density_file df3 "file"`: a voxel grid in the unit cube.
    DensityFile(std::sync::Arc<DensityGrid>),
    /// `slope`: the surface normal's angle to a direction, optionally
    /// mixed with the altitude along another.
    Slope(Box<Slope>),
    /// `facets` (normals only): the normal replaced by the nearest of a
    /// field of random points around it, giving flat facets.
    Facets(Facets),
    /// `aoi`: the angle between the surface normal and the ray, 0 to 1
    /// for 0° to 180°.
    Aoi,
    /// `object { … }`: 1 inside the object, 0 outside.
    Object(std::sync::Arc<ObjectPattern>),
    /// `spiral1 n`.
    Spiral1(i32),
    /// `spiral2 n`.
    Spiral2(i32),
}

impl PatternKind {
    /// Whether the pattern selects discrete entries (frequency 0, no wrapping).
    pub fn is_discrete(&self) -> bool {
        matches!(
            self,
            PatternKind::Checker
                | PatternKind::Hexagon
                | PatternKind::Square
                | PatternKind::Triangular
                | PatternKind::Cubic
                | PatternKind::Object(_)
                | PatternKind::Brick { .. }
        )
    }

    /// The wave a pattern uses unless told otherwise.
    pub fn default_wave(&self) -> Wave {
        match self {
            PatternKind::Marble | PatternKind::Wood | PatternKind::Spiral1(_) | PatternKind::Spiral2(_) => {
                Wave::Triangle
            }
            _ => Wave::Ramp,
        }
    }

    /// Whether the pattern consumes the classic turbulence itself instead of
    /// displacing the point with it.
    pub fn uses_turbulence_internally(&self) -> bool {
        matches!(self, PatternKind::Marble | PatternKind::Wood)
    }
}

/// `facets` settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Facets {
    /// `size`: the facets' size (0.1).
    pub size: f64,
    /// `coords`: 0 facets the normal's direction; otherwise the surface
    /// point is faceted and this scales the perturbation.
    pub coords: f64,
    /// `metric`: the distance exponent (2).
    pub metric: f64,
}

impl Default for Facets {
    fn default() -> Self {
        Facets {
            size: 0.1,
            coords: 0.0,
            metric: 2.0,
        }
    }
}

/// The `object` pattern's object, with the renderer's prepared form of it,
/// made on first use and shared by every thread afterwards.
#[derive(Clone)]
pub struct ObjectPattern {
    /// The object, in pattern space.
    pub object: crate::Object,
    /// The renderer's own form of the object (its type is the renderer's).
    pub prepared: std::sync::OnceLock<std::sync::Arc<dyn std::any::Any + Send + Sync>>,
}

impl ObjectPattern {
    /// The pattern for `object`, not yet prepared.
    pub fn new(object: crate::Object) -> Self {
        ObjectPattern {
            object,
            prepared: std::sync::OnceLock::new(),
        }
    }
}

impl std::fmt::Debug for ObjectPattern {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ObjectPattern").field("object", &self.object).finish()
    }
}

impl PartialEq for ObjectPattern {
    fn eq(&self, other: &Self) -> bool {
        self.object == other.object
    }
}

/// How a pattern value is shaped before the map lookup.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Wave {
    /// The value as is.
    Ramp,
    /// Up and down between 0 and 1.
    Triangle,
    /// `(1 + sin)/2`.
    Sine,
    /// `|sin(v/2)|`.
    Scallop,
    /// `v²(3 − 2v)`.
    Cubic,
    /// `v^e`.
    Poly(f32),
}

/// One entry of a pattern's warp list, in evaluation order.
#[derive(Clone, Debug, PartialEq)]
// Transforms are the common warp; keeping them inline avoids an indirection per evaluation.
#[allow(clippy::large_enum_variant)]
pub enum Warp {
    /// A transformation: the point is mapped through its inverse.
    Transform(Transform),
    /// `warp { turbulence … }`: the point is displaced by vector turbulence.
    Turbulence(Turbulence),
    /// `warp { repeat … }`: space tiled along one axis.
    Repeat {
        /// The axis (0, 1, 2).
        axis: usize,
        /// The tile width (single precision, as POV-Ray stores it).
        width: f32,
        /// Added per tile.
        offset: DVec3,
        /// −1 on flipped axes, +1 elsewhere.
        flip: DVec3,
    },
    /// `warp { black_hole … }`.
    BlackHole(Box<BlackHole>),
    /// `warp { cylindrical | spherical | toroidal | planar … }`: space
    /// mapped onto a surface's coordinates.
    Mapping {
        /// Which mapping.
        kind: MappingWarp,
        /// `orientation` (unit; <0, 0, 1> by default).
        orientation: DVec3,
        /// `dist_exp` (0: distances not used).
        dist_exp: f64,
    },
}

/// The mapping warps.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MappingWarp {
    /// Around the y axis: (angle, y, distance).
    Cylindrical,
    /// Around the origin: (longitude, latitude, distance).
    Spherical,
    /// Around a torus in the xz plane with this major radius.
    Toroidal(f64),
    /// Onto a plane: (x, y, offset).
    Planar(f64),
}

/// A `black_hole` warp.
#[derive(Clone, Debug, PartialEq)]
pub struct BlackHole {
    /// Centre.
    pub centre: DVec3,
    /// Radius of influence.
    pub radius: f64,
    /// `strength`.
    pub strength: f64,
    /// `falloff` (the power).
    pub falloff: f64,
    /// `inverse`: points are pulled in instead of pushed out.
    pub inverse: bool,
    /// `type` (only 0 warps).
    pub kind: i32,
    /// `repeat <v>`: tile sizes, if repeating.
    pub repeat: Option<DVec3>,
    /// `turbulence <v>`: random centre offsets per tile (with repeat).
    pub uncertainty: Option<DVec3>,
}

/// The voxels of a `density_file`, x fastest, then y, then z.
#[derive(Clone, Debug, PartialEq)]
pub struct DensityGrid {
    /// Voxels along x, y and z.
    pub size: [usize; 3],
    /// Values scaled to [0, 1].
    pub values: Vec<f64>,
    /// `interpolate` 0 (none) or 1 (trilinear, wrapping at the far side).
    pub interpolate: u8,
}

/// The settings of a `slope` pattern.
#[derive(Clone, Debug, PartialEq)]
pub struct Slope {
    /// The direction (unit), or the point looked at with `point_at`.
    pub direction: DVec3,
    /// `point_at`: the direction runs from the surface point to `direction`.
    pub point_at: bool,
    /// The slope range's start and width (width 0: no remapping).
    pub range: (f64, f64),
    /// The altitude direction (unit) and its range, if any.
    pub altitude: Option<(DVec3, (f64, f64))>,
    /// Weights of the slope and altitude terms (summing to 1).
    pub weights: (f64, f64),
}

/// `mandel`, `julia` and `magnet`: escape-time fractals of the xy plane.
#[derive(Clone, Debug, PartialEq)]
pub struct Fractal {
    /// Which fractal.
    pub kind: FractalKind,
    /// Iterations before a point counts as inside.
    pub iterations: u32,
    /// `exponent` (2 to 33; mandel and julia only).
    pub exponent: u32,
    /// `exterior` type and factor.
    pub exterior: (u8, f64),
    /// `interior` type and factor.
    pub interior: (u8, f64),
}

/// The fractal families.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FractalKind {
    /// `mandel`: z starts at the point, c is the point.
    Mandel,
    /// `julia <c>`: z starts at the point.
    Julia([f64; 2]),
    /// `magnet 1|2 mandel` or `magnet 1|2 julia <c>`.
    Magnet {
        /// Type 2 (else 1).
        second: bool,
        /// The julia parameter, or None for the mandel form.
        julia: Option<[f64; 2]>,
    },
}

/// A pattern with its modifiers.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    /// The pattern function.
    pub kind: PatternKind,
    /// Applied to the point before evaluation, first to last.
    pub warps: Vec<Warp>,
    /// Classic `turbulence` (applied after the warps, or used by marble/wood/agate).
    pub turbulence: Option<Turbulence>,
    /// `frequency` (0 disables wrapping).
    pub frequency: f32,
    /// `phase`.
    pub phase: f32,
    /// Wave shaping.
    pub wave: Wave,
    /// `noise_generator` (None: the scene's).
    pub noise_generator: Option<u8>,
}

impl Pattern {
    /// A pattern with POV-Ray's default modifiers for its kind.
    pub fn new(kind: PatternKind) -> Self {
        let frequency = if kind.is_discrete() { 0.0 } else { 1.0 };
        let wave = kind.default_wave();
        Pattern {
            kind,
            warps: Vec::new(),
            turbulence: None,
            frequency,
            phase: 0.0,
            wave,
            noise_generator: None,
        }
    }

    /// Composes a transformation into the pattern space. Consecutive
    /// transformations merge into one entry at the head of the list.
    pub fn transform(&mut self, t: &Transform) {
        if let Some(Warp::Transform(head)) = self.warps.first_mut() {
            *head = head.then(t);
        } else {
            self.warps.insert(0, Warp::Transform(*t));
        }
    }

    /// Adds a `warp { }` (warps are applied in reverse order of writing).
    pub fn add_warp(&mut self, w: Warp) {
        self.warps.insert(0, w);
    }
}

/// A map from pattern values to items (colours, pigments, …), kept in the
/// written order as POV-Ray does.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendMap<T> {
    /// `(value, item)` pairs.
    pub entries: Vec<(f32, T)>,
}
