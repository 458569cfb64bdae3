// dispersion: a glass prism-like box and a sphere in front of a striped
// wall; each refraction splits into dispersion_samples bands.
#version 3.7;
global_settings { assumed_gamma 1.0 max_trace_level 10 }
camera { location <0, 1, -5> look_at <0, 0.6, 0> angle 45 }
light_source { <-10, 20, -15> rgb 1 }
plane { z, 3 pigment { gradient x color_map { [0.0 rgb 1] [0.5 rgb 1] [0.5 rgb 0.05] [1 rgb 0.05] } scale 0.3 } finish { ambient 0.3 } }
plane { y, -1 pigment { checker rgb 0.9 rgb 0.4 } }
sphere { <-1, 0.6, 0>, 0.8 pigment { rgbf <1, 1, 1, 0.95> } finish { specular 0.5 } interior { ior 1.5 dispersion 1.15 dispersion_samples 9 } }
box { -0.6, 0.6 rotate <30, 40, 10> translate <1.1, 0.6, 0> pigment { rgbt <1, 1, 1, 0.9> } interior { ior 1.6 dispersion 1.3 } }
