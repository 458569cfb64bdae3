// #version 3.6 without assumed_gamma is legacy too, with the legacy opacity formula.
#version 3.6;
camera { location <0, 1, -4> look_at <0, 0.7, 0> }
light_source { <3, 5, -5> rgb 1 }
background { rgb <0.1, 0.2, 0.4> }
plane { y, 0 pigment { checker rgb 1 rgb <0.2, 0.3, 0.8> } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgbf <1, 0.5, 0.3, 0.5> } }
