// tolerance: close (the variance stop differs from POV-Ray on about 0.3% of pixels, cause not yet found; with variance 0 every pixel is exact)
// Focal blur beyond the 37-point grid (extra lens points from a Halton sequence in free cells), minimum samples, the default confidence and variance.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> aperture 0.8 blur_samples 10, 50 }
light_source { <4, 6, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } }
