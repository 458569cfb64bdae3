// sky tilts the camera's up vector when look_at rebuilds the frame.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> sky <1, 1, 0> look_at <0, 0.5, 0> }
light_source { <-3, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <1,0.4,0.2> } }
