// diffuse a, b: the back side of a thin surface is lit by lights behind it.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1, 0> }
light_source { <0, 3, 5> rgb 1 }
plane { y, 0 pigment { rgb 0.8 } }
box { <-1.5, 0, -0.01>, <1.5, 2, 0.01> pigment { rgb <1, 0.6, 0.3> } finish { ambient 0.05 diffuse 0.6, 0.4 } }
