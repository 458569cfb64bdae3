// The default camera: at the origin looking along +z, right 1.33*x, up y.
#version 3.7;
global_settings { assumed_gamma 1.0 }
light_source { <-3, 5, -4> rgb 1 }
plane { z, 5 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
sphere { <0.8, 0.3, 3>, 0.6 pigment { rgb <1,0.4,0.2> } }
