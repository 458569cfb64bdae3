// quadric: paraboloid, hyperboloid and ellipsoid, clipped by boxes; transformed.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
intersection { quadric { <1, 0, 1>, <0, 0, 0>, <0, -1, 0>, 0 } box { <-1, 0, -1>, <1, 1.5, 1> }
  translate -2.3*x pigment { rgb <1, 0.4, 0.2> } }
intersection { quadric { <1, -1, 1>, <0, 0, 0>, <0, 0, 0>, -0.1 } box { -1, 1 }
  translate y rotate 20*z pigment { rgb <0.2, 0.7, 1> } }
quadric { <1, 2, 1>, <0.3, 0, 0>, <0, 0, 0>, -0.5 scale 1.2 translate <2.3, 0.8, 0> pigment { rgb <0.4, 1, 0.3> } }
