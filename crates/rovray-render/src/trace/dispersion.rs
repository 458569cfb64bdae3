//! Dispersion (`interior { dispersion D dispersion_samples N }`) as POV-Ray
//! 3.7 computes it: a refraction is traced once per spectral band, each
//! band with its own index of refraction, and the results are weighted by
//! the band's hue and averaged; rays inside a band stay in it.

/// The violet end of the spectrum (nm).
const VIOLET: f32 = 380.0;
/// The width of the spectrum (nm).
const BANDWIDTH: f32 = 350.0;
/// The wavelength whose index of refraction is the nominal one (nm).
const CENTRE: f64 = 555.0;

/// POV-Ray's integrated hues by wavelength, from 375 nm in steps of 5 nm
/// (its "variant 3" values: the 3.6 hue formula, taken as gamma 1.8
/// colours, integrated over wavelength).
const HUE_INTEGRAL: [[f32; 3]; 74] = [
    [0.0000, 0.0000, 0.0000],
    [0.0009, 0.0000, 0.0038],
    [0.0029, 0.0000, 0.0113],
    [0.0058, 0.0000, 0.0222],
    [0.0094, 0.0000, 0.0363],
    [0.0135, 0.0000, 0.0534],
    [0.0178, 0.0000, 0.0734],
    [0.0223, 0.0000, 0.0960],
    [0.0267, 0.0000, 0.1210],
    [0.0308, 0.0000, 0.1482],
    [0.0344, 0.0000, 0.1775],
    [0.0374, 0.0000, 0.2085],
    [0.0394, 0.0000, 0.2412],
    [0.0404, 0.0000, 0.2753],
    [0.0404, 0.0000, 0.3106],
    [0.0404, 0.0000, 0.3470],
    [0.0404, 0.0000, 0.3841],
    [0.0404, 0.0000, 0.4219],
    [0.0404, 0.0000, 0.4600],
    [0.0404, 0.0000, 0.4984],
    [0.0404, 0.0000, 0.5368],
    [0.0404, 0.0000, 0.5750],
    [0.0404, 0.0000, 0.6128],
    [0.0404, 0.0000, 0.6500],
    [0.0404, 0.0000, 0.6864],
    [0.0404, 0.0045, 0.7218],
    [0.0404, 0.0131, 0.7560],
    [0.0404, 0.0256, 0.7888],
    [0.0404, 0.0417, 0.8200],
    [0.0404, 0.0612, 0.8494],
    [0.0404, 0.0839, 0.8768],
    [0.0404, 0.1095, 0.9020],
    [0.0404, 0.1378, 0.9248],
    [0.0404, 0.1684, 0.9449],
    [0.0404, 0.2013, 0.9623],
    [0.0404, 0.2360, 0.9767],
    [0.0404, 0.2724, 0.9878],
    [0.0404, 0.3102, 0.9956],
    [0.0404, 0.3492, 0.9997],
    [0.0404, 0.3891, 1.0000],
    [0.0429, 0.4297, 1.0000],
    [0.0502, 0.4707, 1.0000],
    [0.0620, 0.5119, 1.0000],
    [0.0780, 0.5530, 1.0000],
    [0.0979, 0.5937, 1.0000],
    [0.1215, 0.6340, 1.0000],
    [0.1483, 0.6733, 1.0000],
    [0.1781, 0.7117, 1.0000],
    [0.2105, 0.7487, 1.0000],
    [0.2454, 0.7841, 1.0000],
    [0.2823, 0.8178, 1.0000],
    [0.3210, 0.8494, 1.0000],
    [0.3611, 0.8786, 1.0000],
    [0.4024, 0.9054, 1.0000],
    [0.4446, 0.9293, 1.0000],
    [0.4873, 0.9501, 1.0000],
    [0.5302, 0.9677, 1.0000],
    [0.5731, 0.9817, 1.0000],
    [0.6155, 0.9919, 1.0000],
    [0.6573, 0.9981, 1.0000],
    [0.6982, 1.0000, 1.0000],
    [0.7377, 1.0000, 1.0000],
    [0.7756, 1.0000, 1.0000],
    [0.8116, 1.0000, 1.0000],
    [0.8454, 1.0000, 1.0000],
    [0.8767, 1.0000, 1.0000],
    [0.9052, 1.0000, 1.0000],
    [0.9306, 1.0000, 1.0000],
    [0.9525, 1.0000, 1.0000],
    [0.9707, 1.0000, 1.0000],
    [0.9849, 1.0000, 1.0000],
    [0.9947, 1.0000, 1.0000],
    [0.9998, 1.0000, 1.0000],
    [1.0000, 1.0000, 1.0000],
];

/// One band of the spectrum a dispersed ray carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpectralBand {
    wavelength: f32,
    bandwidth: f32,
}

impl SpectralBand {
    /// Band `i` of `n` equal bands from violet to red.
    pub fn new(i: u32, n: u32) -> Self {
        SpectralBand {
            wavelength: VIOLET + BANDWIDTH * ((i as f32 + 0.5) / n as f32),
            bandwidth: BANDWIDTH / n as f32,
        }
    }

    /// The band's index of refraction for a nominal (relative) `ior` and
    /// dispersion ratio `dispersion`.
    pub fn ior(&self, ior: f64, dispersion: f64) -> f64 {
        ior * dispersion.powf(-(self.wavelength as f64 - CENTRE) / BANDWIDTH as f64)
    }

    /// The band's colour weight: the hue integral across the band, scaled
    /// so that all bands of a spectrum add up to about white times their
    /// number.
    pub fn hue(&self) -> [f32; 3] {
        let hi = hue_integral((self.wavelength + self.bandwidth / 2.0) as f64);
        let lo = hue_integral((self.wavelength - self.bandwidth / 2.0) as f64);
        let k = (BANDWIDTH as f64 / self.bandwidth as f64) as f32;
        [(hi[0] - lo[0]) * k, (hi[1] - lo[1]) * k, (hi[2] - lo[2]) * k]
    }
}

/// The integrated hue at `wavelength`, interpolated in the table.
fn hue_integral(wavelength: f64) -> [f32; 3] {
    let last = HUE_INTEGRAL.len() - 1;
    let mut offset = ((wavelength - 375.0) / 5.0).clamp(0.0, last as f64);
    let index = (offset as usize).min(last - 1);
    offset -= index as f64;
    let (a, b) = (HUE_INTEGRAL[index], HUE_INTEGRAL[index + 1]);
    let (wa, wb) = ((1.0 - offset) as f32, offset as f32);
    [a[0] * wa + b[0] * wb, a[1] * wa + b[1] * wb, a[2] * wa + b[2] * wb]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bands_cover_the_spectrum_and_add_up_to_white() {
        let n = 7;
        let mut sum = [0.0f32; 3];
        for i in 0..n {
            let h = SpectralBand::new(i, n).hue();
            for c in 0..3 {
                sum[c] += h[c] / n as f32;
            }
        }
        for s in sum {
            assert!((s - 1.0).abs() < 0.01, "{sum:?}");
        }
        // With a dispersion ratio above 1 violet's ratio is above the nominal one.
        assert!(SpectralBand::new(0, n).ior(1.5, 1.1) > 1.5);
        assert!(SpectralBand::new(n - 1, n).ior(1.5, 1.1) < 1.5);
    }
}
