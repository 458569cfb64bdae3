// camera { normal { } }: every ray direction is perturbed by a normal pattern evaluated at the image coordinates (not moved by camera transformations).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -6> look_at <0, 0.5, 0> normal { ripples 0.4 scale 0.05 } rotate 5*y }
light_source { <4, 6, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.2 } }
sphere { <0, 1, 0>, 1 pigment { rgb <0.9, 0.4, 0.2> } finish { phong 0.6 } }
