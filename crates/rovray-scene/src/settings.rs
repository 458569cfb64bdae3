//! `global_settings` and the scene-wide defaults.

use crate::Rgb;

/// Scene-wide settings.
#[derive(Clone, Debug, PartialEq)]
pub struct GlobalSettings {
    /// `assumed_gamma`, if the scene gave one.
    pub assumed_gamma: Option<f32>,
    /// Maximum number of reflect/refract interactions along a path.
    pub max_trace_level: u32,
    /// Rays whose weight falls below this are not traced.
    pub adc_bailout: f32,
    /// Multiplies every finish's ambient term.
    pub ambient_light: Rgb,
    /// Index of refraction of the atmosphere.
    pub ior: f32,
    /// Noise generator of patterns that do not choose one (1, 2 or 3).
    pub noise_generator: u8,
    /// Number of wave sources of `ripples` and `waves`.
    pub number_of_waves: u32,
    /// `irid_wavelength`: the wavelengths iridescence uses per channel.
    pub irid_wavelength: Rgb,
}

impl Default for GlobalSettings {
    fn default() -> Self {
        GlobalSettings {
            assumed_gamma: None,
            max_trace_level: 5,
            adc_bailout: 1.0 / 255.0,
            ambient_light: Rgb::WHITE,
            ior: 1.0,
            noise_generator: 2,
            number_of_waves: 10,
            irid_wavelength: Rgb::new(0.70, 0.52, 0.48),
        }
    }
}
