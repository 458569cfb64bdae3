// intersection keeps the volume inside every child.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
intersection { sphere { <0, 0.8, 0>, 0.9 pigment { rgb <1, 0.4, 0.2> } }
  box { <-0.7, 0.1, -0.7>, <0.7, 1.5, 0.7> pigment { rgb <0.3, 0.6, 1> } } }
