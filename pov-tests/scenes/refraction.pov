// Refraction through a glass sphere and a glass box (interior ior).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1.5, -4> look_at <0, 0.8, 0> }
light_source { <5, 8, -6> rgb 1 }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
sphere { <-0.8, 0.8, 0>, 0.8 pigment { rgbt <1, 1, 1, 0.95> } finish { phong 0.5 } interior { ior 1.5 } }
box { <0.4, 0, -0.3>, <1.4, 1.2, 0.7> pigment { rgbf <0.6, 1, 0.6, 0.9> } interior { ior 1.3 } }
