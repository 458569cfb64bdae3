// Focal blur with variance 0: every pixel traces all 19 lens samples (sub-pixel positions, lens grid, jitter and camera vectors exact).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.8, 0> aperture 0.6 focal_point <0, 1, 0> blur_samples 19 confidence 0.8 variance 0 }
light_source { <4, 6, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } }
sphere { <1.8, 0.6, 3>, 0.6 pigment { rgb <0.2, 0.6, 0.9> } }
sphere { <-1.5, 0.4, -2>, 0.4 pigment { rgb <0.3, 0.9, 0.3> } }
