//! Patterns: functions from a point in pattern space to a value, shared by
//! pigments, normals and texture maps.

use crate::Transform;
use glam::DVec3;

/// The pattern functions rovray evaluates.
#[derive(Clone, Debug, PartialEq)]
pub enum PatternKind {
    /// `checker`: alternates 0 and 1 on unit cubes.
    Checker,
    /// `gradient <v>`: distance along the (normalised) vector.
    Gradient(DVec3),
}

impl PatternKind {
    /// Whether the pattern selects discrete entries (frequency 0, no wrapping).
    pub fn is_discrete(&self) -> bool {
        matches!(self, PatternKind::Checker)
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
pub enum Warp {
    /// A transformation: the point is mapped through its inverse.
    Transform(Transform),
}

/// A pattern with its modifiers.
#[derive(Clone, Debug, PartialEq)]
pub struct Pattern {
    /// The pattern function.
    pub kind: PatternKind,
    /// Applied to the point before evaluation, first to last.
    pub warps: Vec<Warp>,
    /// `frequency` (0 disables wrapping).
    pub frequency: f32,
    /// `phase`.
    pub phase: f32,
    /// Wave shaping.
    pub wave: Wave,
}

impl Pattern {
    /// A pattern with POV-Ray's default modifiers for its kind.
    pub fn new(kind: PatternKind) -> Self {
        let frequency = if kind.is_discrete() { 0.0 } else { 1.0 };
        Pattern {
            kind,
            warps: Vec::new(),
            frequency,
            phase: 0.0,
            wave: Wave::Ramp,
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
}

/// A map from pattern values to items (colours, pigments, …), kept in the
/// written order as POV-Ray does.
#[derive(Clone, Debug, PartialEq)]
pub struct BlendMap<T> {
    /// `(value, item)` pairs.
    pub entries: Vec<(f32, T)>,
}
