// shadowless: no shadow test and no highlights, diffuse as usual.
#version 3.7;
global_settings { assumed_gamma 1.0 }
camera { location <0, 2, -5> look_at <0, 0.5, 0> }
light_source { <3, 5, -3> rgb 1 shadowless }
plane { y, 0 pigment { rgb 1 } }
sphere { <0, 0.8, 0>, 0.8 pigment { rgb <1,0.5,0.3> } finish { phong 1 specular 1 } }
