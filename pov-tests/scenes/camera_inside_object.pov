// A camera inside objects starts with their interiors (here a half-space and
// a glass box around the camera), so refraction at their surfaces is right.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -3> look_at <0, 0.8, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.8, 0.3, 0.2> } }
box { <-4, 0.01, -3.5>, <4, 3, -1> pigment { rgbt 1 } interior { ior 1.2 } }
sphere { <0, 0.8, 1>, 0.8 pigment { rgb <0.3, 0.6, 1> } }
plane { -z, -5 pigment { rgb <0.9, 0.9, 0.6> } }
