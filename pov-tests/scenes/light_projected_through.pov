// projected_through: light only reaches points whose light ray passes through a disc.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 6, -6> look_at <0, 0, 0> }
light_source { <0, 6, 0> rgb 1 projected_through { disc { <0, 4, 0>, y, 1 } } }
light_source { <4, 5, -4> rgb 0.2 shadowless projected_through { box { <2.5, 2, -2.5>, <3, 3, -2> } } }
plane { y, 0 pigment { rgb 1 } }
sphere { <0.5, 0.5, 0>, 0.5 pigment { rgb <1, 0.5, 0.3> } }
