// camera normal on a fisheye: the pattern point is the fisheye's (phi, theta).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { fisheye angle 100 location <0, 2, -4> look_at <0, 0.5, 0> normal { spherical 0.3 scale 0.5 } }
light_source { <4, 6, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.3, 0.6, 0.9> } }
