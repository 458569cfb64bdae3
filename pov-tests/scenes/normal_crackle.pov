// crackle as a normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.2, -4> look_at <0, 0.6, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { y, 0 pigment { rgb <0.9, 0.8, 0.7> } normal { crackle 0.5 scale 0.3 } finish { phong 0.5 } }
sphere { <0, 0.9, 0.5>, 0.9 pigment { rgb <1, 0.6, 0.4> } normal { crackle 0.5 scale 0.3 } finish { phong 0.8 specular 0.3 } }
