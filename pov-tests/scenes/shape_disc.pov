// disc: plain, with hole, tilted, scaled non-uniformly; seen from both sides.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 3, -6> look_at <0, 1, 0> }
light_source { <3, 8, -5> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
disc { <-2.2, 1, 0>, <0, 0, -1>, 0.9 pigment { rgb <1, 0.4, 0.2> } }
disc { <0, 1, 0>, <0.3, 1, -0.5>, 1, 0.4 pigment { rgb <0.2, 0.7, 1> } }
disc { <2.2, 1, 0>, z, 0.8, 0.2 scale <1, 1.5, 1> rotate <20, 30, 0> pigment { rgb <0.4, 1, 0.3> } }
disc { <0, 0.01, -2>, y, 0.5 pigment { rgb <1, 1, 0.3> } }
