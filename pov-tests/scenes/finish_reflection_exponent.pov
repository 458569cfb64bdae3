// reflection_exponent curves the reflected colour.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.6, 0> }
light_source { <4, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { <-1.3, 0.6, 0.5>, 0.6 pigment { rgb <0.2, 0.9, 0.3> } }
sphere { <0.3, 0.8, 0>, 0.8 pigment { rgb <1, 0.5, 0.2> } finish { reflection { 0.5 exponent 2 } } }
