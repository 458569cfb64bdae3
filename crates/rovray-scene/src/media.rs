//! Participating media (`media { }`) in an interior or as the atmosphere:
//! absorption, emission and scattering scaled by densities, integrated
//! along rays by the renderer.

use crate::{Pigment, Rgb, Transform};

/// One `media { }` block.
#[derive(Clone, Debug, PartialEq)]
pub struct Media {
    /// `method` 1, 2 or 3 (adaptive).
    pub method: u8,
    /// `intervals`.
    pub intervals: usize,
    /// `samples min, max`.
    pub samples: (usize, usize),
    /// `jitter`.
    pub jitter: f64,
    /// `aa_threshold`.
    pub aa_threshold: f64,
    /// `aa_level`.
    pub aa_level: i32,
    /// `confidence`.
    pub confidence: f64,
    /// `variance`.
    pub variance: f64,
    /// `ratio`: the share of intervals given to lit stretches.
    pub ratio: f64,
    /// `absorption`.
    pub absorption: Rgb,
    /// `emission`.
    pub emission: Rgb,
    /// `scattering` colour.
    pub scattering: Rgb,
    /// Scattering type 1 (isotropic) to 5 (Henyey-Greenstein).
    pub scattering_type: i32,
    /// `eccentricity` (type 5).
    pub eccentricity: f64,
    /// `extinction`: how much scattering takes from the ray.
    pub extinction: f64,
    /// Densities, multiplied (the last written first, as POV-Ray lists them).
    pub densities: Vec<Pigment>,
}

impl Media {
    /// POV-Ray's built-in defaults (method 1, 10 intervals, 1 sample).
    pub fn legacy() -> Self {
        Media {
            method: 1,
            intervals: 10,
            samples: (1, 1),
            jitter: 0.0,
            aa_threshold: 0.1,
            aa_level: 3,
            confidence: 0.9,
            variance: 1.0 / 128.0,
            ratio: 0.9,
            absorption: Rgb::BLACK,
            emission: Rgb::BLACK,
            scattering: Rgb::BLACK,
            scattering_type: 1,
            eccentricity: 0.0,
            extinction: 1.0,
            densities: Vec::new(),
        }
    }

    /// Moves the densities parsed so far (media and object transformations).
    pub fn transform(&mut self, t: &Transform) {
        for d in &mut self.densities {
            d.transform(t);
        }
    }
}
