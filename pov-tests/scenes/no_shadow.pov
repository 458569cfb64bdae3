// no_shadow objects cast no shadow but are visible.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 4, -6> look_at <0, 0, 0> }
light_source { <2, 6, -2> rgb 1 }
plane { y, 0 pigment { rgb 1 } }
box { <-1.5, 0, -0.5>, <-0.5, 1, 0.5> pigment { rgb <0.3,0.6,1> } no_shadow }
sphere { <1, 0.6, 0>, 0.6 pigment { rgb <1,0.4,0.2> } }
