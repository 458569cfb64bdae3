// A filtering blocker tints the shadow by its colour (both surfaces).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> }
light_source { <0, 8, -1> rgb 1 }
plane { y, 0 pigment { rgb 1 } }
box { <-1.5, 1, -1>, <1.5, 1.3, 1> pigment { rgbf <1, 0.5, 0, 0.9> } }
