// #version 3.7 without assumed_gamma implies a working gamma of 1.0.
#version 3.7;
camera { location <0, 1, -4> look_at <0, 0.7, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgbt <1, 0.5, 0.3, 0.4> } }
