// polygon: a tilted polygon with a hole (two loops), one that is closed automatically, transformed.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 1, 0> }
light_source { <4, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
polygon { 10, <0, 0>, <2, 0>, <2, 2>, <0, 2>, <0, 0>, <0.5, 0.5>, <1.5, 0.5>, <1.5, 1.5>, <0.5, 1.5>, <0.5, 0.5>
  translate <-2.5, 0.2, 0> rotate -10*y pigment { rgb <1, 0.5, 0.2> } }
polygon { 5, <0, 0, 0>, <1, 0.5, 0.2>, <1.5, 1.8, 0.5>, <0.2, 2, 0.3>, <-0.3, 1, 0.1>
  rotate 25*y translate <0.8, 0.1, 0> pigment { rgb <0.3, 0.6, 1> } finish { phong 0.5 } }
