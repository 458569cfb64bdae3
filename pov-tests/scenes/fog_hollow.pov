// fog is only computed inside hollow objects: a non-hollow box hides it, a hollow one shows it; the camera starts inside a hollow sphere.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 1, -5> look_at <0, 1, 0> }
light_source { <3, 5, -4> rgb 1 }
sphere { <0, 1, -5>, 1 hollow pigment { rgbt 1 } }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.3 } hollow }
box { <-2.5, 0.2, -1>, <-0.5, 2, 6> pigment { rgbt <1, 1, 1, 0.9> } }
box { <0.5, 0.2, -1>, <2.5, 2, 6> pigment { rgbt <1, 1, 1, 0.9> } hollow }
sphere { <-1.5, 1, 5>, 0.5 pigment { rgb <1, 0.3, 0.3> } }
sphere { <1.5, 1, 5>, 0.5 pigment { rgb <1, 0.3, 0.3> } }
fog { distance 5 rgb <0.5, 0.6, 0.8> }
