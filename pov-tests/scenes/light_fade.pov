// fade_distance and fade_power: a linear and a quadratic fade, and a brightening near the light.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 7, -7> look_at <0, 0, 0> }
light_source { <-2.5, 1, 0> rgb 1 fade_distance 1.5 fade_power 2 }
light_source { <2.5, 1, 0> rgb <0.4, 0.6, 1> fade_distance 3 fade_power 1 }
plane { y, 0 pigment { rgb 1 } }
