// A transmitting blocker dims the shadow without tint; rgbft mixes both.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> }
light_source { <0, 8, -1> rgb 1 }
plane { y, 0 pigment { rgb 1 } }
box { <-2, 1, -1>, <-0.2, 1.3, 1> pigment { rgbt <0.2, 0.2, 1, 0.6> } }
box { <0.2, 1, -1>, <2, 1.3, 1> pigment { rgbft <1, 0.5, 0.25, 0.5, 0.3> } }
