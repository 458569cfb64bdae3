// Layered textures: upper layers with filter/transmit show the lower ones.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -4> look_at <0, 0.8, 0> }
light_source { <3, 5, -5> rgb 1 }
background { rgb <0, 0.3, 0> }
sphere { <0, 0.8, 0>, 1
  texture { pigment { rgb <1, 0, 0> } }
  texture { pigment { checker rgbt <0, 0, 1, 0.5> rgbf <1, 1, 0.5, 0.6> scale 0.25 } finish { phong 0.5 } } }
