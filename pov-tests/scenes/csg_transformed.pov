// Transformations of CSG nodes apply to every child and texture inside.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
difference {
  box { <-1, -1, -1>, <1, 1, 1> pigment { checker rgb <1, 0.5, 0.2> rgb <0.5, 0.2, 0.1> scale 0.5 } }
  sphere { 0, 1.25 pigment { rgb <0.3, 0.9, 0.3> } }
  rotate <20, 35, 0> scale 0.7 translate <0, 0.9, 0> }
