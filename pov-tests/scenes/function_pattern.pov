// Functions: a declared function with parameters, internal functions from functions.inc, function and pigment_pattern patterns, parse-time calls.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "functions.inc"
camera { location <0, 3, -6> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
#declare Ring = function(a, b, c) { sqrt(pow(a, 2) + c * c) - 1.5 + b * 0 }
#declare K = Ring(1.5, 0, 0);
plane { y, 0 pigment { function { abs(Ring(x, y, z)) * 2 - K } color_map { [0 rgb <1, 0.5, 0.2>] [1 rgb 0.9] } } }
sphere { <-1.6, 1, 0>, 1 pigment { function { f_noise3d(x * 3, y * 3, z * 3) + 0.1 * f_sphere(x, y, z, 0.5) } } }
box { <0.5, 0, -0.5>, <2.5, 2, 0.5> pigment { pigment_pattern { checker rgb 0.2 rgb 0.9 scale 0.4 } color_map { [0 rgb <0.2, 0.3, 1>] [1 rgb <1, 1, 0.3>] } } }
#if (f_rounded_box(0.3, 0.2, 0.1, 0.1, 0.5, 0.5, 0.5) < 0)
  sphere { <0, 2.6, 0.5>, 0.3 pigment { rgb <0.3, 1, 0.3> } }
#end
