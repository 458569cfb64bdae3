// Functions evaluated while parsing (a height_field grid, a call in an expression) use the scene's noise_generator set so far.
#version 3.7;
global_settings { assumed_gamma 1.0 noise_generator 1 }
camera { location <0, 2.2, -2.6> look_at <0, 0.2, 0> angle 45 }
light_source { <3, 6, -4> rgb 1 }
background { rgb <0.2, 0.3, 0.5> }
#declare P = pigment { bozo scale 0.15 }
#declare F = function { pigment { P } }
height_field { function 60, 60 { pigment { P } } translate <-0.5, 0, -0.5> scale <2, 0.4, 2> pigment { rgb <0.8, 0.7, 0.5> } }
sphere { <0, 0.5 + F(0.3, 0.4, 0.1).red, 0>, 0.15 pigment { rgb <0.9, 0.2, 0.2> } }
