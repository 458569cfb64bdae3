// A background with transmit is premultiplied by (1 - transmit) in 3.7.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.7, 0> }
light_source { <3, 5, -5> rgb 1 }
background { rgbt <0.4, 0.8, 1, 0.5> }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <1, 0.5, 0.3> } }
