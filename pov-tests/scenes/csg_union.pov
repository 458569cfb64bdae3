// union keeps every child surface (visible through a transparent union).
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
union { sphere { <-0.4, 0.8, 0>, 0.7 } box { <0, 0.2, -0.5>, <1.2, 1.4, 0.5> }
  pigment { rgbf <1, 0.7, 0.5, 0.6> } }
