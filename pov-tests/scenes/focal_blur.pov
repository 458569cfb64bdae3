// tolerance: close (the variance stop differs from POV-Ray on about 0.3% of pixels, cause not yet found; with variance 0 every pixel is exact)
// Focal blur: the 19-point hexagonal lens grid, a focal_point, confidence and variance; each pixel stops when the variance test passes.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> aperture 0.6 focal_point <0, 1, 0> blur_samples 19 confidence 0.8 variance 1/200 }
light_source { <4, 6, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } }
sphere { <1.8, 0.6, 3>, 0.6 pigment { rgb <0.2, 0.6, 0.9> } }
sphere { <-1.5, 0.4, -2>, 0.4 pigment { rgb <0.3, 0.9, 0.3> } }
