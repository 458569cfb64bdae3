// cylinder: closed, open (inner wall visible), transformed, and in CSG.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -7> look_at <0, 0.5, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
cylinder { <-2.5, 0, 0>, <-2.5, 2, 0>, 0.7 pigment { rgb <1, 0.4, 0.2> } }
cylinder { <0, 0.2, 0>, <0, 1.6, 0.5>, 0.8 open pigment { rgb <0.2, 0.7, 1> } }
cylinder { <1.5, 0.5, -1>, <3.2, 0.5, 1>, 0.4 scale <1, 2, 1> rotate 10*z pigment { rgb <0.4, 1, 0.3> } }
difference { cylinder { <0, 0, -2.5>, <0, 0.8, -2.5>, 0.6 } cylinder { <0, -1, -2.5>, <0, 1, -2.5>, 0.3 }
  pigment { rgb <1, 1, 0.3> } }
