// global ambient_light scales every ambient term.
#version 3.7;
global_settings { assumed_gamma 1.0 ambient_light <0.5, 0.8, 2> }
camera { location <0, 2, -5> look_at <0, 0.6, 0> }
light_source { <4, 6, -4> rgb 1 }
plane { y, 0 pigment { checker rgb 0.9 rgb 0.5 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <1, 0.5, 0.2> } finish { ambient 0.3 } }
