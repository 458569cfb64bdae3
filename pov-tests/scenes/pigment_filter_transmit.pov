// filter tints what is seen through a surface, transmit passes it unchanged.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1, 0> }
light_source { <2, 5, -5> rgb 1 }
plane { z, 2 pigment { checker rgb 1 rgb <0.2,0.3,0.8> } }
box { <-2.4, 0.2, 0>, <-0.9, 1.8, 0.1> pigment { rgbf <1, 0.3, 0.3, 0.7> } }
box { <-0.75, 0.2, 0>, <0.75, 1.8, 0.1> pigment { rgbt <1, 0.3, 0.3, 0.7> } }
box { <0.9, 0.2, 0>, <2.4, 1.8, 0.1> pigment { color 0.5 } }
