// The standard colors.inc, used from the system include folder.
#version 3.7;
global_settings { assumed_gamma 1.0 }
#include "colors.inc"
camera { location <0, 2, -5> look_at <0, 0.7, 0> }
light_source { <3, 8, -5> color White }
plane { y, 0 pigment { checker color Gray80 color MidnightBlue } }
sphere { <-1, 0.7, 0>, 0.7 pigment { color Orange } }
sphere { <1, 0.7, 0>, 0.7 pigment { color NeonPink * 0.8 } }
