// A negative right vector before look_at keeps a mirrored view.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> right -1.33*x look_at <0, 0.5, 0> }
light_source { <-3, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
sphere { <1, 0.7, 0>, 0.7 pigment { rgb <1,0.4,0.2> } }
box { <-2, 0, -0.5>, <-1, 1, 0.5> pigment { rgb <0.3,1,0.3> } }
