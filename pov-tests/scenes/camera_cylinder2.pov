// The cylinder 2 angle 120 camera, looking at a textured room from inside it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { cylinder 2 angle 120 location <0.3, 1.2, -1> look_at <0, 1, 2> right 1.5*x up 1.1*y }
light_source { <2, 3, -2> rgb 1 }
box { <-4, 0, -4>, <4, 4, 4> inverse pigment { checker rgb <1, 0.6, 0.3> rgb <0.3, 0.5, 1> scale 0.5 } }
sphere { <0, 1, 1.5>, 0.5 pigment { rgb <0.3, 1, 0.4> } finish { phong 0.5 } }
cylinder { <-2, 0, 3>, <-2, 3, 3>, 0.3 pigment { rgb 1 } }
