// transform { } blocks, identifiers and inverse.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare T = transform { rotate 45*y translate <1, 0, 0> }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
box { <-0.4, 0, -0.4>, <0.4, 0.8, 0.4> pigment { rgb <1, 0.4, 0.2> } transform T }
box { <-0.4, 0, -0.4>, <0.4, 0.8, 0.4> pigment { rgb <0.2, 0.4, 1> } transform { T inverse } }
