// parallel lights: one point light and one spotlight made parallel (no cone), with shadows.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 5, -7> look_at <0, 0.5, 0> }
light_source { <3, 4, -3> rgb <1, 0.9, 0.8> parallel point_at <0, 0, 0> }
light_source { <-5, 3, 0> rgb <0.3, 0.4, 0.8> spotlight parallel point_at <0, 0, 1> radius 5 falloff 8 }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 1, 0>, 1 pigment { rgb <1, 0.5, 0.3> } finish { specular 0.6 } }
box { <-2.5, 0, 1>, <-1.5, 2, 1.5> pigment { rgb 0.8 } }
