// assumed_gamma 2.2: colours are decoded with gamma 2.2 before the sRGB curve.
#version 3.7;
global_settings { assumed_gamma 2.2 }
camera { location <0, 1, -4> look_at <0, 0.7, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <1, 0.5, 0.3> } finish { phong 0.6 } }
