// difference: later children are cut away; cut surfaces keep their own texture.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
difference { box { <-1, 0, -1>, <1, 1.5, 1> pigment { rgb <0.3, 0.6, 1> } }
  sphere { <0, 1.5, -1>, 1 pigment { rgb <1, 0.9, 0.2> } }
  sphere { <1, 0.4, -0.5>, 0.5 } }
