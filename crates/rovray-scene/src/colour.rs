//! Colours as POV-Ray stores them: single-precision channels.
//!
//! POV-Ray keeps every colour channel in `float`, rounding after each
//! operation; keeping `f32` here is what makes 8-bit output match.

use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Sub};

/// Luminance weights POV-Ray uses for "grey" everywhere in the renderer.
pub const GREY_WEIGHTS: [f32; 3] = [0.297, 0.589, 0.114];

/// A pure red/green/blue triple (light colours, finish terms, ray results).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Rgb {
    /// Red.
    pub r: f32,
    /// Green.
    pub g: f32,
    /// Blue.
    pub b: f32,
}

impl Rgb {
    /// Black.
    pub const BLACK: Rgb = Rgb::splat(0.0);
    /// White.
    pub const WHITE: Rgb = Rgb::splat(1.0);

    /// A colour from its three channels.
    pub const fn new(r: f32, g: f32, b: f32) -> Self {
        Rgb { r, g, b }
    }

    /// The same value in every channel.
    pub const fn splat(v: f32) -> Self {
        Rgb { r: v, g: v, b: v }
    }

    /// POV-Ray's luminance, `0.297 r + 0.589 g + 0.114 b`.
    pub fn grey(self) -> f32 {
        GREY_WEIGHTS[0] * self.r + GREY_WEIGHTS[1] * self.g + GREY_WEIGHTS[2] * self.b
    }

    /// The largest channel.
    pub fn max_channel(self) -> f32 {
        self.r.max(self.g).max(self.b)
    }

    /// The largest absolute channel.
    pub fn max_abs(self) -> f32 {
        self.r.abs().max(self.g.abs()).max(self.b.abs())
    }

    /// True when every channel is below `eps` in magnitude.
    pub fn is_near_zero(self, eps: f32) -> bool {
        self.r.abs() < eps && self.g.abs() < eps && self.b.abs() < eps
    }

    /// Applies `f` to each channel.
    pub fn map(self, f: impl Fn(f32) -> f32) -> Rgb {
        Rgb::new(f(self.r), f(self.g), f(self.b))
    }
}

impl Add for Rgb {
    type Output = Rgb;
    fn add(self, o: Rgb) -> Rgb {
        Rgb::new(self.r + o.r, self.g + o.g, self.b + o.b)
    }
}

impl AddAssign for Rgb {
    fn add_assign(&mut self, o: Rgb) {
        *self = *self + o;
    }
}

impl Sub for Rgb {
    type Output = Rgb;
    fn sub(self, o: Rgb) -> Rgb {
        Rgb::new(self.r - o.r, self.g - o.g, self.b - o.b)
    }
}

impl Mul for Rgb {
    type Output = Rgb;
    fn mul(self, o: Rgb) -> Rgb {
        Rgb::new(self.r * o.r, self.g * o.g, self.b * o.b)
    }
}

impl MulAssign for Rgb {
    fn mul_assign(&mut self, o: Rgb) {
        *self = *self * o;
    }
}

impl Mul<f32> for Rgb {
    type Output = Rgb;
    fn mul(self, k: f32) -> Rgb {
        Rgb::new(self.r * k, self.g * k, self.b * k)
    }
}

impl MulAssign<f32> for Rgb {
    fn mul_assign(&mut self, k: f32) {
        *self = *self * k;
    }
}

impl Div<f32> for Rgb {
    type Output = Rgb;
    fn div(self, k: f32) -> Rgb {
        Rgb::new(self.r / k, self.g / k, self.b / k)
    }
}

/// A full POV-Ray colour: red, green, blue, filter and transmit.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub struct Rgbft {
    /// Red.
    pub r: f32,
    /// Green.
    pub g: f32,
    /// Blue.
    pub b: f32,
    /// Filter: light passing through is tinted by the colour.
    pub f: f32,
    /// Transmit: light passing through is unchanged.
    pub t: f32,
}

impl Rgbft {
    /// A colour from its five channels.
    pub const fn new(r: f32, g: f32, b: f32, f: f32, t: f32) -> Self {
        Rgbft { r, g, b, f, t }
    }

    /// An opaque colour.
    pub const fn opaque(rgb: Rgb) -> Self {
        Rgbft::new(rgb.r, rgb.g, rgb.b, 0.0, 0.0)
    }

    /// The red, green and blue channels.
    pub fn rgb(self) -> Rgb {
        Rgb::new(self.r, self.g, self.b)
    }

    /// The five channels in order.
    pub fn to_array(self) -> [f32; 5] {
        [self.r, self.g, self.b, self.f, self.t]
    }

    /// A colour from five channels in order.
    pub fn from_array(a: [f32; 5]) -> Self {
        Rgbft::new(a[0], a[1], a[2], a[3], a[4])
    }

    /// True when neither filter nor transmit is set.
    pub fn is_opaque(self) -> bool {
        self.f == 0.0 && self.t == 0.0
    }

    /// Light passing through a surface of this colour: `rgb·f + t` per channel.
    pub fn transmittance(self) -> Rgb {
        Rgb::new(
            self.r * self.f + self.t,
            self.g * self.f + self.t,
            self.b * self.f + self.t,
        )
    }
}
