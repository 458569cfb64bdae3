// Nested CSG: a difference of unions and intersections.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
difference {
  union { box { <-1, 0, -1>, <1, 1, 1> } sphere { <0, 1, 0>, 0.8 } }
  intersection { sphere { <0, 1, -1>, 0.8 } box { <-2, 0.5, -2>, <2, 3, 0> } }
  pigment { rgb <0.9, 0.5, 0.3> } }
