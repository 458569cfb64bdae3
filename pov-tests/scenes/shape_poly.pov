// poly: a quartic (tanglecube), a cubic (monkey saddle) and a sturm poly, clipped.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
intersection {
  quartic { <1, 0, 0, 0, 0, 0, 0, 0, 0, -5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, -5, 0, 0, 0, 0, 1, 0, -5, 0, 11.8> }
  sphere { 0, 3.5 } scale 0.4 translate <-2, 1.2, 0> pigment { rgb <1, 0.4, 0.2> } }
intersection {
  cubic { <1, 0, 0, 0, 0, 0, 0, -3, 0, 0, 0, 0, 0, 0, 0, -1, 0, 0, 0, 0> }
  box { -0.9, 0.9 } translate <1.5, 1, 0> pigment { rgb <0.2, 0.7, 1> } }
intersection {
  poly { 4, <1, 0, 0, 0, 0, 0, 0, 0, 0, -5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, -5, 0, 0, 0, 0, 1, 0, -5, 0, 11.8> sturm }
  sphere { 0, 3.5 } scale 0.25 rotate 30*y translate <0, 0.8, -2.5> pigment { rgb <0.4, 1, 0.3> } }
