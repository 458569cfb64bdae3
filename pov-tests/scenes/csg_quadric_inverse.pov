// A quadric subtracted from another (and an inverse quadric in an intersection): inversion negates the coefficients.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -7> look_at <0, 0.8, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
difference {
  quadric { <1, 0, 1>, <0, 0, 0>, <0, 1, 0>, 0 scale <1, 2, 0.4> }
  quadric { <1, 0, 1>, <0, 0, 0>, <0, 1, 0>, 0 scale <0.9, 2, 1.5> translate -0.2*y }
  rotate 180*x translate <-1.5, 2, 0> pigment { rgb <1, 0.6, 0.2> } }
intersection {
  box { -1, 1 }
  quadric { <1, 1, 0>, <0, 0, 0>, <0, 0, 0>, -0.4 inverse }
  translate <1.5, 1, 0> rotate 20*y pigment { rgb <0.3, 0.6, 1> } }
