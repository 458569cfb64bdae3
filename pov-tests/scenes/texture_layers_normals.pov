// Each texture layer has its own normal; #default supplies one too.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare N = normal { bumps 0.7 scale 0.1 }
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 texture { pigment { checker rgb 1 rgb 0.5 } normal { N } }
  texture { pigment { rgbt <0.2, 0.3, 1, 0.6> } normal { ripples 0.3 frequency 5 } finish { phong 0.6 } } }
#default { normal { dents 0.5 scale 0.2 } }
sphere { <0, 0.9, 0.5>, 0.9 pigment { rgb <1, 0.5, 0.3> } finish { phong 0.9 } }
