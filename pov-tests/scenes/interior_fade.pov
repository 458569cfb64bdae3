// fade_distance and fade_power attenuate light inside an object.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
box { <-1.8, 0, -0.5>, <-0.3, 1.5, 0.5> pigment { rgbt 1 } interior { fade_distance 0.5 fade_power 2 fade_color <1, 0.3, 0> } }
sphere { <0.9, 0.8, 0>, 0.8 pigment { rgbt 1 } interior { ior 1.2 fade_distance 1 fade_power 1001 } }
