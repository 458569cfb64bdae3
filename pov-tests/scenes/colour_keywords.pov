// Colour syntax: red/green/blue/filter/transmit modifiers and colour arithmetic.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#declare Orange = rgb <1, 0.5, 0>;
camera { location <0, 1, -5> look_at <0, 0.8, 0> }
light_source { <3, 5, -5> rgb 1 }
plane { z, 2 pigment { checker rgb 1 rgb 0 } }
sphere { <-1.5, 0.8, 0>, 0.6 pigment { color red 0.2 green 0.8 blue 0.4 } }
sphere { <0, 0.8, 0>, 0.6 pigment { color Orange * 0.5 + <0, 0, 0.5> } }
sphere { <1.5, 0.8, 0>, 0.6 pigment { color Orange transmit 0.5 } }
