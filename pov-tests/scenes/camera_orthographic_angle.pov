// orthographic with angle: width = 2 |look_at - location| tan(angle/2).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { orthographic location <0, 2, -6> look_at <0, 0.5, 0> angle 30 }
light_source { <-3, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
sphere { <0, 0.7, 0>, 0.7 pigment { rgb <1,0.4,0.2> } }
