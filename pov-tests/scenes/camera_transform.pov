// Camera transformations apply after the camera vectors are resolved.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0, -5> look_at 0 rotate <25, -30, 0> translate <0, 0.5, 0> }
light_source { <-3, 6, -4> rgb 1 }
plane { y, -0.5 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
sphere { <0, 0.3, 0>, 0.8 pigment { rgb <1,0.4,0.2> } }
