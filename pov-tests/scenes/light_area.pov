// area_light: a 5x5 grid, a 3x1 line and an adaptive 9x9 grid, without jitter.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -6> look_at <0, 0, 0> }
light_source { <-3, 5, -2> rgb 0.5 area_light <2, 0, 0>, <0, 0, 2>, 5, 5 }
light_source { <3, 5, 0> rgb 0.4 area_light <3, 0, 0>, <0, 0, 0>, 3, 1 }
light_source { <0, 6, 3> rgb 0.3 area_light <1.5, 0, 0>, <0, 1.5, 0>, 9, 9 adaptive 1 }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <1, 0.8, 0.4> } }
box { <-2.5, 0, 0.5>, <-1.5, 1.2, 1.5> pigment { rgb <0.4, 0.7, 1> } }
