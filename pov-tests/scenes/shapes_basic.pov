// sphere, box and plane, including a tilted plane with a non-unit normal.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <1.5, 3, -5> look_at <0, 0.7, 0> }
light_source { <4, 7, -3> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { <-1.2, 0.7, 0>, 0.7 pigment { rgb <1, 0.4, 0.2> } }
box { <0.2, 0, -0.5>, <1.4, 1.2, 0.7> pigment { rgb <0.3, 0.6, 1> } }
plane { <0, 2, -2>, -2 pigment { rgb <0.6, 1, 0.6> } }
