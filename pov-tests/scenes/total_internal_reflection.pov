// Light leaving a dense medium at a grazing angle is totally reflected.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 0.6, -4> look_at <0, 0.6, 0> }
light_source { <3, 6, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
box { <-1.2, 0.1, -1>, <1.2, 1.2, 1> pigment { rgbt <1, 1, 1, 0.9> } interior { ior 2.2 } rotate 40*y }
