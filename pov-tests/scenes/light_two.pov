// Two lights add up; each casts its own shadow.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 0.5, 0> }
light_source { <4, 5, -3> rgb <0.9, 0.5, 0.5> }
light_source { <-4, 5, -3> rgb <0.4, 0.5, 0.9> }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb 1 } finish { phong 0.6 } }
